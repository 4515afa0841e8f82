#include "toml_from_python.hpp"

#include <memory>

namespace formsim::python {

namespace {

[[noreturn]] void unsupported(const py::handle& value, const std::string& path) {
  const std::string type = py::str(py::type::handle_of(value).attr("__name__"));
  throw py::type_error((path.empty() ? std::string("the entry") : path) + ": a " + type +
                       " has no TOML form (use a bool, int, float, str, list or dict)");
}

std::unique_ptr<toml::node> tomlNode(const py::handle& value, const std::string& path);

std::unique_ptr<toml::array> tomlArray(const py::handle& sequence, const std::string& path) {
  auto array = std::make_unique<toml::array>();
  std::size_t i = 0;
  for (const py::handle item : sequence) {
    const std::unique_ptr<toml::node> node = tomlNode(item, path + "[" + std::to_string(i++) + "]");
    array->push_back(std::move(*node));
  }
  return array;
}

std::unique_ptr<toml::node> tomlNode(const py::handle& value, const std::string& path) {
  // bool before int: Python's bool is an int.
  if (PyBool_Check(value.ptr())) return std::make_unique<toml::value<bool>>(value.cast<bool>());
  if (PyLong_Check(value.ptr())) return std::make_unique<toml::value<std::int64_t>>(value.cast<std::int64_t>());
  if (PyFloat_Check(value.ptr())) return std::make_unique<toml::value<double>>(value.cast<double>());
  if (PyUnicode_Check(value.ptr())) return std::make_unique<toml::value<std::string>>(value.cast<std::string>());
  if (PyDict_Check(value.ptr())) return std::make_unique<toml::table>(tomlTable(value, path));
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) return tomlArray(value, path);
  // A numpy array (ids[1:2]) is the list of its items: item() would take a one-element
  // array for its one value.
  if (py::hasattr(value, "ndim") && py::hasattr(value, "tolist") && value.attr("ndim").cast<int>() > 0) {
    return tomlNode(value.attr("tolist")(), path);
  }
  // A numpy scalar (np.float64 is a float already; np.int64, np.bool_ and np.str_ are
  // not): its item() is the Python value.
  if (py::hasattr(value, "dtype") && py::hasattr(value, "item")) {
    const py::object item = value.attr("item")();
    if (!py::hasattr(item, "dtype")) return tomlNode(item, path);
  }
  unsupported(value, path);
}

}  // namespace

toml::table tomlTable(const py::handle& dict, const std::string& path) {
  if (!PyDict_Check(dict.ptr())) unsupported(dict, path);
  toml::table table;
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(dict)) {
    if (!PyUnicode_Check(key.ptr()))
      throw py::type_error((path.empty() ? std::string("the entry") : path) + ": keys must be strings");
    const std::string name = key.cast<std::string>();
    const std::string where = path.empty() ? name : path + "." + name;
    table.insert_or_assign(name, std::move(*tomlNode(value, where)));
  }
  return table;
}

}  // namespace formsim::python
