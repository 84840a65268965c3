// The extension module _cmcl behind the Python package cmcl (docs/python.md): its parts, and the
// project's errors as Python exceptions carrying the messages the command line prints.

#include "bindings.hpp"
#include "cli.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/core/media_plugin.hpp"
#include "cmcl/localization/exchange/external.hpp"

#include <filesystem>

PYBIND11_MODULE(_cmcl, m) {
  namespace py = pybind11;
  m.doc() = "The C++ core of the Python package cmcl; use cmcl, not this module.";
  // Bad input (a file, a key, a value) and wrong use: what the command line exits 2 on.
  static py::exception<cmcl::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<cmcl::apps::UsageError> usage_error(m, "UsageError", PyExc_ValueError);
  // A method written in Python that failed, or returned what the wire cannot carry.
  static py::exception<cmcl::localization::ExternalMethodError> method_error(m, "MethodError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const cmcl::InputError& e) {
      input_error(e.what());
    } catch (const cmcl::apps::UsageError& e) {
      usage_error(e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      input_error(e.what());  // a path the system refuses: bad input, as on the command line
    } catch (const cmcl::localization::ExternalMethodError& e) {
      method_error(e.what());
    }
  });
  // The media plugin (drawing, images, video) lies beside this module.
  m.def("_set_media_plugin_dir", [](const std::string& dir) { cmcl::set_media_plugin_dir(dir); });
  cmcl::python::add_methods(m);
  cmcl::python::add_runs(m);
}
