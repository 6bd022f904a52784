#include "symremesh/pipeline/report.h"

#include <cmath>

namespace symremesh {

nlohmann::json toJson(const RepairReport& r) {
  return {{"input_vertices", r.inputVertices},   {"input_faces", r.inputFaces},
          {"welded_vertices", r.weldedVertices}, {"unreferenced_vertices", r.unreferencedVertices},
          {"degenerate_faces", r.degenerateFaces}, {"duplicate_faces", r.duplicateFaces},
          {"flap_faces", r.flapFaces},
          {"reoriented_faces", r.reorientedFaces}, {"split_vertices", r.splitVertices},
          {"components", r.components},          {"border_edges", r.borderEdges},
          {"output_vertices", r.outputVertices}, {"output_faces", r.outputFaces}};
}

nlohmann::json toJson(const MeshStats& s) {
  nlohmann::json j = {{"vertices", s.vertices},
                      {"faces", s.faces},
                      {"components", s.components},
                      {"border_edges", s.borderEdges},
                      {"non_manifold_edges", s.nonManifoldEdges},
                      {"non_manifold_vertices", s.nonManifoldVertices},
                      {"misoriented_edges", s.misorientedEdges},
                      {"degenerate_faces", s.degenerateFaces},
                      {"manifold", s.manifold},
                      {"oriented", s.oriented},
                      {"closed", s.closed}};
  if (s.selfIntersecting) j["self_intersecting"] = *s.selfIntersecting;
  else j["self_intersecting"] = nullptr;
  return j;
}

nlohmann::json toJson(const EvaluateResult& r) {
  nlohmann::json j = {{"rmsd", r.rmsd},
                      {"hausdorff", r.hausdorff},
                      {"rms_original_to_result", r.rmsForward},
                      {"rms_result_to_original", r.rmsBackward},
                      {"symmetry_error", r.symmetryErrorResult},
                      {"symmetry_error_original", r.symmetryErrorOriginal},
                      {"diagonal", r.diagonal},
                      {"original", toJson(r.original)},
                      {"result", toJson(r.result)}};
  // Exact mirror partners of the result's vertices, per plane.
  nlohmann::json paired = nlohmann::json::array(), supportedPaired = nlohmann::json::array(),
                 supported = nlohmann::json::array();
  for (const PairedVertices& p : r.pairedVertices) {
    paired.push_back(p.pairedFraction);
    supportedPaired.push_back(p.supportedPairedFraction ? nlohmann::json(*p.supportedPairedFraction)
                                                        : nlohmann::json(nullptr));
    supported.push_back(p.supportedVertexFraction);
  }
  j["paired_fraction"] = paired;
  j["supported_paired_fraction"] = supportedPaired;
  j["supported_vertex_fraction"] = supported;
  if (!r.symmetryErrorSelected.empty()) {  // the faces of proxies that pair (run, remesh)
    nlohmann::json rmsOf = nlohmann::json::array(), maxOf = nlohmann::json::array(),
                   fraction = nlohmann::json::array();
    for (const auto& e : r.symmetryErrorSelected) {
      rmsOf.push_back(e ? nlohmann::json(e->rms) : nlohmann::json(nullptr));
      maxOf.push_back(e ? nlohmann::json(e->max) : nlohmann::json(nullptr));
      fraction.push_back(e ? e->faceFraction : 0.0);
    }
    j["symmetry_error_paired"] = rmsOf;
    j["symmetry_error_paired_max"] = maxOf;
    j["paired_face_fraction"] = fraction;
  }
  return j;
}

nlohmann::json toJson(const std::vector<StageTiming>& timings) {
  nlohmann::json j = nlohmann::json::object();
  for (const StageTiming& t : timings) j[t.stage] = t.seconds;
  return j;
}

std::array<std::uint8_t, 3> idColor(int id) {
  // Golden-ratio hue steps, alternating saturation/value bands.
  const double h = std::fmod(0.13 + 0.618033988749895 * id, 1.0) * 6.0;
  const double s = (id % 3 == 0) ? 0.55 : (id % 3 == 1 ? 0.75 : 0.9);
  const double v = (id % 2 == 0) ? 0.95 : 0.8;
  const int i = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double rgb[3];
  switch (i) {
    case 0: rgb[0] = v; rgb[1] = t; rgb[2] = p; break;
    case 1: rgb[0] = q; rgb[1] = v; rgb[2] = p; break;
    case 2: rgb[0] = p; rgb[1] = v; rgb[2] = t; break;
    case 3: rgb[0] = p; rgb[1] = q; rgb[2] = v; break;
    case 4: rgb[0] = t; rgb[1] = p; rgb[2] = v; break;
    default: rgb[0] = v; rgb[1] = p; rgb[2] = q; break;
  }
  return {static_cast<std::uint8_t>(255 * rgb[0]), static_cast<std::uint8_t>(255 * rgb[1]),
          static_cast<std::uint8_t>(255 * rgb[2])};
}

}  // namespace symremesh
