// CGAL 5.5's Variational_shape_approximation (plain L2,1 VSA, sequential), the baseline of the
// benchmarks, behind one small class so its heavy headers are compiled in one translation unit.
// HIERARCHICAL seeding, run(N) Lloyd iterations, extract_mesh with CGAL's defaults.
#pragma once

#include "symremesh/core/surface_mesh.h"
#include "symremesh/core/types.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace symremesh::bench {

class CgalVsa {
 public:
  explicit CgalVsa(const SurfaceMesh& mesh);  // the mesh must outlive this object
  ~CgalVsa();
  CgalVsa(const CgalVsa&) = delete;
  CgalVsa& operator=(const CgalVsa&) = delete;

  void seed(int maxProxies);      // initialize_seeds, HIERARCHICAL
  void run(int iterations);       // Lloyd iterations
  bool extractMesh();             // extract_mesh with the defaults; CGAL's "is a polygon mesh" verdict
  std::size_t proxies() const;    // as CGAL reports them
  std::vector<int> faceProxies() const;  // per face (in face index order): its proxy
  IndexedMesh output() const;     // anchors and indexed triangles, after extractMesh()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace symremesh::bench
