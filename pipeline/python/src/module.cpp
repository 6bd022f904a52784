// symremesh._symremesh: the compiled half of the Python module (docs/python.md). It converts numpy
// arrays and Python values, releases the GIL around the work, and maps the typed errors to Python
// exceptions; the package's __init__.py gives the public names (Plane, Result, remesh, ...).
// Free of CGAL: the pipeline is reached through calls.h.
#include "calls.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/mesh_io.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <optional>

namespace py = pybind11;

namespace symremesh::python {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double),
              "vertices are handed over as a float64 (n, 3) view");
static_assert(sizeof(std::array<int, 3>) == 3 * sizeof(std::int32_t),
              "faces as an int32 (m, 3) view");

// The exception types, created once at import (held for the life of the interpreter).
PyObject* errorType = nullptr;
PyObject* inputErrorType = nullptr;
PyObject* outputErrorType = nullptr;

// --- Python values <-> JSON (options, planes and reports) ---

nlohmann::json toJson(py::handle v) {
  if (v.is_none()) return nullptr;
  if (PyBool_Check(v.ptr())) return v.ptr() == Py_True;
  // A numpy scalar (np.int64, np.float32, np.bool_) as the Python value it holds.
  if (py::isinstance(v, py::module_::import("numpy").attr("generic"))) return toJson(v.attr("item")());
  if (PyLong_Check(v.ptr()) || (PyIndex_Check(v.ptr()) && !PyFloat_Check(v.ptr()))) {
    int overflow = 0;
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
    if (!index) throw py::error_already_set();
    const long long value = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (overflow > 0) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(index.ptr());
      if (PyErr_Occurred()) {
        PyErr_Clear();
        throw UsageError("integer out of range: " + py::str(v).cast<std::string>());
      }
      return u;
    }
    if (overflow < 0) throw UsageError("integer out of range: " + py::str(v).cast<std::string>());
    return value;
  }
  if (PyFloat_Check(v.ptr())) return PyFloat_AsDouble(v.ptr());
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::dict>(v)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& item : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first)) throw UsageError("dictionary keys must be strings");
      out[item.first.cast<std::string>()] = toJson(item.second);
    }
    return out;
  }
  if (py::isinstance<py::array>(v)) return toJson(v.attr("tolist")());
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    nlohmann::json out = nlohmann::json::array();
    for (const py::handle item : v) out.push_back(toJson(item));
    return out;
  }
  if (PyNumber_Check(v.ptr()) && py::hasattr(v, "__float__")) return PyFloat_AsDouble(v.ptr());
  throw UsageError("unsupported value " + py::repr(v).cast<std::string>());
}

py::object fromJson(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& item : j) out.append(fromJson(item));
      return std::move(out);
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& item : j.items()) out[py::str(item.key())] = fromJson(item.value());
      return std::move(out);
    }
    default:
      return py::none();
  }
}

// --- arrays ---

std::string describe(const py::array& a) {
  std::string shape = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
  shape += a.ndim() == 1 ? ",)" : ")";
  return py::str(a.dtype()).cast<std::string>() + " array of shape " + shape;
}

py::array asArray(py::handle v, const char* name) {
  if (v.is_none()) throw py::value_error(std::string(name) + ": expected an array, got None");
  py::array a = py::array::ensure(v);
  if (!a)
    throw py::value_error(std::string(name) + ": not an array: " + py::repr(v).cast<std::string>());
  return a;
}

// A (n, 3) array of floats, finite and within the readers' coordinate range, as positions.
std::vector<Vec3> positionsFrom(py::handle v, const char* name) {
  const py::array a = asArray(v, name);
  const char kind = a.dtype().kind();
  if (a.ndim() != 2 || a.shape(1) != 3 || kind != 'f' || a.shape(0) == 0) {
    throw py::value_error(std::string(name) +
                          ": expected a non-empty float array of shape (n, 3), got " + describe(a));
  }
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!d) throw py::value_error(std::string(name) + ": cannot be read as float64");
  const std::size_t n = static_cast<std::size_t>(d.shape(0));
  const double* x = d.data();
  std::vector<Vec3> positions(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double c = x[3 * i + k];
      if (!std::isfinite(c) || std::abs(c) > kMaxCoordinate) {
        throw py::value_error(std::string(name) + ": vertex " + std::to_string(i) +
                              " has a coordinate that is " +
                              (std::isfinite(c) ? "beyond 1e60" : "NaN or infinite"));
      }
      positions[i][k] = c;
    }
  }
  return positions;
}

// A (m, 3) array of integers, each a vertex index below `vertices`, as triangles.
std::vector<std::array<int, 3>> trianglesFrom(py::handle v, const char* name,
                                              std::size_t vertices) {
  const py::array a = asArray(v, name);
  const char kind = a.dtype().kind();
  if (a.ndim() != 2 || a.shape(1) != 3 || (kind != 'i' && kind != 'u') || a.shape(0) == 0) {
    throw py::value_error(std::string(name) +
                          ": expected a non-empty integer array of shape (m, 3), got " +
                          describe(a));
  }
  const auto d = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!d) throw py::value_error(std::string(name) + ": cannot be read as int64");
  const std::size_t m = static_cast<std::size_t>(d.shape(0));
  const std::int64_t* x = d.data();
  std::vector<std::array<int, 3>> triangles(m);
  for (std::size_t f = 0; f < m; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t i = x[3 * f + k];
      if (i < 0 || static_cast<std::uint64_t>(i) >= vertices) {
        throw py::value_error(std::string(name) + ": face " + std::to_string(f) +
                              " has vertex index " + std::to_string(i) + ", outside [0, " +
                              std::to_string(vertices) + ")");
      }
      triangles[f][k] = static_cast<int>(i);
    }
  }
  return triangles;
}

IndexedMesh meshFrom(py::handle vertices, py::handle faces, const char* vname, const char* fname) {
  IndexedMesh mesh;
  mesh.positions = positionsFrom(vertices, vname);
  mesh.triangles = trianglesFrom(faces, fname, mesh.positions.size());
  return mesh;
}

// Zero-copy: the array views the vector's memory, which the capsule owns from now on.
template <typename T, typename Element>
py::array_t<T> viewOf(std::vector<Element>&& values, std::size_t columns) {
  auto* owner = new std::vector<Element>(std::move(values));
  py::capsule free(owner, [](void* p) { delete static_cast<std::vector<Element>*>(p); });
  const py::ssize_t n = static_cast<py::ssize_t>(owner->size());
  const T* data = owner->empty() ? nullptr : reinterpret_cast<const T*>(owner->data());
  if (columns == 1) return py::array_t<T>({n}, {static_cast<py::ssize_t>(sizeof(T))}, data, free);
  return py::array_t<T>(
      {n, static_cast<py::ssize_t>(columns)},
      {static_cast<py::ssize_t>(sizeof(Element)), static_cast<py::ssize_t>(sizeof(T))}, data, free);
}

py::tuple meshArrays(IndexedMesh&& mesh) {
  return py::make_tuple(viewOf<double>(std::move(mesh.positions), 3),
                        viewOf<std::int32_t>(std::move(mesh.triangles), 3));
}

// --- progress: the user's callback, and Ctrl-C, between the stages of a run ---

// Thrown through the pipeline when the callback raised (or Ctrl-C arrived); the Python error is
// kept and raised once the work has unwound.
struct ProgressStopped : std::exception {};

class ProgressRelay {
 public:
  explicit ProgressRelay(py::object callback) : callback_(std::move(callback)) {}

  ProgressCallback callback() {
    return [this](std::string_view stage, double fraction) {
      py::gil_scoped_acquire gil;
      if (error_) throw ProgressStopped();
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!callback_.is_none()) callback_(py::str(stage.data(), stage.size()), fraction);
      } catch (py::error_already_set& e) {
        error_ = std::move(e);
        throw ProgressStopped();
      }
    };
  }

  // Runs `work` without the GIL; raises the callback's error when it stopped the work.
  template <typename Work>
  auto run(Work&& work) {
    std::optional<decltype(work())> result;
    {
      py::gil_scoped_release release;
      try {
        result.emplace(work());
      } catch (const ProgressStopped&) {
      }
    }
    if (error_) throw *error_;
    return std::move(*result);
  }

 private:
  py::object callback_;
  std::optional<py::error_already_set> error_;
};

// --- the functions behind __init__.py ---

py::dict runFunction(py::object vertices, py::object faces, const std::string& planeChoice,
                     py::object planes, const std::string& planesFile, py::dict options,
                     bool remesh, const std::string& input, const std::string& output,
                     py::object progress) {
  RunCall call;
  call.planeChoice = planeChoice == "detect"  ? PlaneChoice::kDetect
                     : planeChoice == "given" ? PlaneChoice::kGiven
                                              : PlaneChoice::kNone;
  if (!planes.is_none()) call.givenPlanes = toJson(planes);
  call.planesFile = planesFile;
  call.options = toJson(options);
  call.remesh = remesh;
  call.input = input;
  call.output = output;
  std::optional<IndexedMesh> mesh;
  if (!vertices.is_none() || !faces.is_none())
    mesh = meshFrom(vertices, faces, "vertices", "faces");
  ProgressRelay relay(std::move(progress));
  const ProgressCallback cb = relay.callback();
  RunOutput out = relay.run([&] { return runCall(mesh ? &*mesh : nullptr, call, cb); });
  py::dict result;
  result["report"] = fromJson(out.report);
  result["planes"] = fromJson(out.planes);
  const py::tuple arrays = meshArrays(std::move(out.mesh));
  result["vertices"] = arrays[0];
  result["faces"] = arrays[1];
  result["proxy_of_face"] = viewOf<std::int32_t>(std::move(out.proxyOfFace), 1);
  return result;
}

py::tuple loadFunction(const std::string& path) {
  MeshAttributes attributes;
  attributes.faceIdName = "proxy";
  IndexedMesh mesh;
  {
    py::gil_scoped_release release;
    mesh = readMeshFile(path, attributes);
  }
  py::dict extra;
  if (!attributes.faceIds.empty())
    extra["proxy"] = viewOf<std::int32_t>(std::move(attributes.faceIds), 1);
  if (!attributes.faceColors.empty())
    extra["face_colors"] = viewOf<std::uint8_t>(std::move(attributes.faceColors), 3);
  const py::tuple arrays = meshArrays(std::move(mesh));
  return py::make_tuple(arrays[0], arrays[1], extra);
}

// One attribute array: `count` rows of `columns` values of T, or none.
template <typename T, typename Element>
std::vector<Element> attributeFrom(py::handle v, const char* name, std::size_t count,
                                   std::size_t columns) {
  if (v.is_none()) return {};
  const py::array a = asArray(v, name);
  const bool shapeOk = columns == 1
                           ? a.ndim() == 1
                           : a.ndim() == 2 && a.shape(1) == static_cast<py::ssize_t>(columns);
  if (!shapeOk || static_cast<std::size_t>(a.shape(0)) != count) {
    throw py::value_error(std::string(name) + ": expected " + std::to_string(count) + " rows of " +
                          std::to_string(columns) + ", got " + describe(a));
  }
  const auto d = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!d)
    throw py::value_error(std::string(name) + ": cannot be read as " +
                          py::str(py::dtype::of<T>()).cast<std::string>());
  std::vector<Element> out(count);
  std::memcpy(out.data(), d.data(), count * sizeof(Element));
  return out;
}

void saveFunction(const std::string& path, py::object vertices, py::object faces, bool force,
                  py::object faceIds, const std::string& faceIdName, py::object faceColors,
                  py::object vertexValues, const std::string& vertexValueName,
                  py::object vertexColors) {
  const IndexedMesh mesh = meshFrom(vertices, faces, "vertices", "faces");
  MeshAttributes a;
  a.faceIds = attributeFrom<std::int32_t, int>(faceIds, "face_ids", mesh.numFaces(), 1);
  if (!a.faceIds.empty()) a.faceIdName = faceIdName;
  a.faceColors = attributeFrom<std::uint8_t, std::array<std::uint8_t, 3>>(faceColors, "face_colors",
                                                                          mesh.numFaces(), 3);
  a.vertexValues =
      attributeFrom<float, float>(vertexValues, "vertex_values", mesh.numVertices(), 1);
  if (!a.vertexValues.empty()) a.vertexValueName = vertexValueName;
  a.vertexColors = attributeFrom<std::uint8_t, std::array<std::uint8_t, 3>>(
      vertexColors, "vertex_colors", mesh.numVertices(), 3);
  py::gil_scoped_release release;
  checkOutputPath(path, force);
  writeMeshFile(path, mesh, a);
}

py::object evaluateFunction(py::object v1, py::object f1, py::object v2, py::object f2,
                            py::object planes, py::dict options) {
  const IndexedMesh original = meshFrom(v1, f1, "original vertices", "original faces");
  const IndexedMesh result = meshFrom(v2, f2, "result vertices", "result faces");
  const nlohmann::json p = planes.is_none() ? nlohmann::json::array() : toJson(planes);
  const nlohmann::json o = toJson(options);
  nlohmann::json out;
  {
    py::gil_scoped_release release;
    out = evaluateCall(original, result, p, o);
  }
  return fromJson(out);
}

PyObject* newException(const char* name, PyObject* bases, const char* doc) {
  PyObject* type = PyErr_NewExceptionWithDoc(name, doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  return type;
}

}  // namespace
}  // namespace symremesh::python

PYBIND11_MODULE(_symremesh, m) {
  using namespace symremesh::python;
  m.doc() = "The compiled half of symremesh; use the package symremesh (docs/python.md).";

  errorType = newException("symremesh.Error", PyExc_Exception, "A symremesh run failed.");
  inputErrorType = newException(
      "symremesh.InputError",
      py::make_tuple(py::handle(errorType), py::handle(PyExc_ValueError)).release().ptr(),
      "The input cannot be read or is not a usable mesh or planes file.");
  outputErrorType =
      newException("symremesh.OutputError",
                   py::make_tuple(py::handle(errorType), py::handle(PyExc_OSError)).release().ptr(),
                   "An output cannot be written (missing folder, permissions, an existing "
                   "file without force=True).");
  m.attr("Error") = py::handle(errorType);
  m.attr("InputError") = py::handle(inputErrorType);
  m.attr("OutputError") = py::handle(outputErrorType);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const symremesh::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const symremesh::InputError& e) {
      PyErr_SetString(inputErrorType, e.what());
    } catch (const symremesh::OutputError& e) {
      PyErr_SetString(outputErrorType, e.what());
    } catch (const symremesh::Error& e) {
      PyErr_SetString(errorType, e.what());
    }
  });

  m.def("run", &runFunction, py::arg("vertices"), py::arg("faces"), py::arg("plane_choice"),
        py::arg("planes"), py::arg("planes_file"), py::arg("options"), py::arg("remesh"),
        py::arg("input"), py::arg("output"), py::arg("progress"),
        "The pipeline on arrays (or on the file `input` when both arrays are None).");
  m.def("load", &loadFunction, py::arg("path"), "(vertices, faces, attributes) of a mesh file.");
  m.def("save", &saveFunction, py::arg("path"), py::arg("vertices"), py::arg("faces"),
        py::arg("force"), py::arg("face_ids"), py::arg("face_id_name"), py::arg("face_colors"),
        py::arg("vertex_values"), py::arg("vertex_value_name"), py::arg("vertex_colors"),
        "Writes a mesh file atomically.");
  m.def("evaluate", &evaluateFunction, py::arg("vertices"), py::arg("faces"),
        py::arg("result_vertices"), py::arg("result_faces"), py::arg("planes"), py::arg("options"),
        "The evaluation document.");
  m.def(
      "check_planes", [](py::object planes) { return fromJson(checkPlanes(toJson(planes))); },
      py::arg("planes"), "The planes as complete planes-file dicts; ValueError for a bad one.");
  m.def("expand_inputs", &expandInputsCall, py::arg("inputs"),
        "The mesh files of files and folders, as `symremesh run` expands them (InputError).");
  m.def("expand_template", &expandTemplateCall, py::arg("pattern"), py::arg("input"),
        "The pattern with every {name} replaced by the input's file name without extension.");
  m.def(
      "item_summary",
      [](py::object report) { return fromJson(batchItemSummaryCall(toJson(report))); },
      py::arg("report"), "A file's entry in a batch summary, from its report.");
  m.def("check_output_path", &checkOutputPathCall, py::arg("path"), py::arg("overwrite"),
        "OutputError where the folder is missing or not writable, or the file exists without "
        "overwrite.");
}
