// The 'agm' Python module: the exception translations and each binding file's part.

#include "bindings.hpp"

namespace agm::python {
namespace {

void translateErrors(py::module_& m) {
  // agm::Error (bad input, bad files: the message names the file, the field and what was
  // expected) becomes agm.Error, a RuntimeError.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const Error& e) {
      error(e.what());
    } catch (const ValueError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const TypeError& e) {
      PyErr_SetString(PyExc_TypeError, e.what());
    }
  });
}

}  // namespace
}  // namespace agm::python

PYBIND11_MODULE(agm, m) {
  namespace ap = agm::python;
  m.doc() = "agm: adaptive 2D occupancy grid maps on a multiway tree (Zhou et al.)";
  m.attr("__version__") = AGM_VERSION;
  ap::translateErrors(m);
  ap::bindScanTypes(m);
  ap::bindGrids(m);
  ap::bindQueries(m);
  ap::bindMatching(m);
  ap::bindIo(m);
  ap::bindSim(m);
  ap::bindMapping(m);
  ap::bindBench(m);
}
