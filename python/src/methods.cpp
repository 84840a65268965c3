// The exchange methods from Python: compress and mmd over numpy arrays, and methods written in
// Python registered as methods of the registry (docs/python.md, "Methods written in Python").

#include "bindings.hpp"

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"
#include "cmcl/localization/kernel_thinning.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>

namespace cmcl::python {
namespace {

using localization::MethodId;

/// Coordinates beyond this are refused, as `cmcl compress` refuses them (docs/cli.md).
constexpr double kMaxCoordinate = 1e6;

std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out += (i ? ", " : "") + std::to_string(a.shape(i));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

/// Weights for `n` points: uniform for None, else n finite values >= 0 with a sum > 0.
std::vector<double> weight_vector(const py::handle& weights, std::size_t n, const std::string& what) {
  if (weights.is_none()) return std::vector<double>(n, 1.0 / static_cast<double>(n));
  const auto w = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(weights);
  if (!w || w.ndim() != 1 || static_cast<std::size_t>(w.shape(0)) != n) {
    throw py::value_error(what + ": expected an array of " + std::to_string(n) + " weights, one per point" +
                          (w ? ", got shape " + shape_text(w) : ""));
  }
  std::vector<double> out(w.data(), w.data() + n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(out[i] >= 0.0) || !std::isfinite(out[i])) throw py::value_error(what + "[" + std::to_string(i) + "]: expected a weight >= 0");
    total += out[i];
  }
  if (!(total > 0.0) || !std::isfinite(total)) throw py::value_error(what + ": expected weights with a finite sum > 0");
  return out;
}

std::optional<MethodId> method_named(const std::string& name) {
  const auto method = MethodId::parse(name);
  if (!method || method->is_mcl()) {
    throw py::value_error("method: expected one of " + localization::method_names(" ", false) + ", got '" + name + "'");
  }
  return method;
}

py::array_t<double> matrix(std::size_t rows, std::size_t columns) {
  return py::array_t<double>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
}

/// The message as Python sees it: its method, elements, encoded bytes and geometry.
py::dict message_dict(const localization::ExchangeMessage& message, const std::string& method) {
  const auto bytes = localization::encode_message(message);
  const auto g = localization::message_geometry(message);
  py::array_t<double> points = matrix(g.points.size(), 2), weights(static_cast<py::ssize_t>(g.weights.size()));
  std::memcpy(points.mutable_data(), g.points.data(), g.points.size() * sizeof(Eigen::Vector2d));  // two doubles each, packed
  std::copy(g.weights.begin(), g.weights.end(), weights.mutable_data());
  py::array_t<double> means = matrix(g.gaussians.size(), 2);
  py::array_t<double> covariances({static_cast<py::ssize_t>(g.gaussians.size()), py::ssize_t{2}, py::ssize_t{2}});
  double* mean = means.mutable_data();
  double* covariance = covariances.mutable_data();
  for (const auto& gaussian : g.gaussians) {
    *mean++ = gaussian.mean_m.x(), *mean++ = gaussian.mean_m.y();
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) *covariance++ = gaussian.covariance_m2(r, c);
    }
  }
  py::array_t<double> boxes = matrix(g.boxes.size(), 5);
  double* box = boxes.mutable_data();
  for (const auto& b : g.boxes) *box++ = b.min_m.x(), *box++ = b.min_m.y(), *box++ = b.max_m.x(), *box++ = b.max_m.y(), *box++ = b.density;
  py::dict out;
  out["method"] = method;
  out["size"] = message.size();
  out["bytes"] = py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  out["points"] = points;
  out["weights"] = weights;
  out["means"] = means;
  out["covariances"] = covariances;
  out["boxes"] = boxes;
  return out;
}

py::dict compress(const py::handle& points, const py::handle& weights, const std::string& method_name, std::optional<int> budget,
                  std::uint64_t seed, double lambda2) {
  const auto method = method_named(method_name);
  if (budget && (*budget < 1 || *budget > 1000000)) throw py::value_error("budget: expected 1 to 1000000, got " + std::to_string(*budget));
  if (budget && method->info()->size_meaning.empty()) throw py::value_error("budget: " + method_name + " decides its own output size");
  if (!(lambda2 > 0.0) || !std::isfinite(lambda2)) throw py::value_error("lambda2: expected a kernel bandwidth > 0, m^2");
  const auto p = point_array(points, "points");
  const auto n = static_cast<std::size_t>(p.shape(0));
  // Kept per thread, as the exchange keeps its copies: memory taken and given back at every call
  // costs more in page faults than the copy itself (docs/benchmarks.md, "Python").
  thread_local localization::ParticleSet set;
  set.x.resize(n), set.y.resize(n), set.theta.assign(n, 0.0);
  const double* data = p.data();
  for (std::size_t i = 0; i < n; ++i) set.x[i] = data[2 * i], set.y[i] = data[2 * i + 1];
  set.weight = weight_vector(weights, n, "weights");
  localization::ExchangeMessage message;
  double compress_ms = 0.0;
  {
    py::gil_scoped_release release;  // a method written in Python takes it back
    const auto start = std::chrono::steady_clock::now();
    message = localization::compress_point_set(*method, set, budget, lambda2, seed);
    compress_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  py::dict out = message_dict(message, method_name);
  out["compress_ms"] = compress_ms;
  return out;
}

localization::PointSet2 point_set(const py::array_t<double, py::array::c_style>& a) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(a.data(), a.shape(0), 2);
}

double mmd(const py::handle& a, const py::handle& b, const py::handle& weights_a, const py::handle& weights_b, double lambda2) {
  if (!(lambda2 > 0.0) || !std::isfinite(lambda2)) throw py::value_error("lambda2: expected a kernel bandwidth > 0, m^2");
  const auto p = point_array(a, "a"), q = point_array(b, "b");
  auto wa = weight_vector(weights_a, static_cast<std::size_t>(p.shape(0)), "weights_a");
  auto wb = weight_vector(weights_b, static_cast<std::size_t>(q.shape(0)), "weights_b");
  for (auto* w : {&wa, &wb}) {
    double total = 0.0;
    for (double v : *w) total += v;
    for (double& v : *w) v /= total;
  }
  const localization::PointSet2 ps = point_set(p), qs = point_set(q);
  py::gil_scoped_release release;
  return localization::mmd(ps, wa, qs, wb, lambda2);
}

/// The random stream handed to a method written in Python: a copy of the method's own, put back
/// after the call, so that what the function draws is what the run goes on from.
struct PyRng {
  Rng rng;
};

/// A Python function as a registered compression. The function is held by a pointer whose
/// deleter takes the interpreter's lock, so that the compression can be copied and dropped on
/// any thread.
localization::ExternalCompress python_compress(py::function f, localization::ExternalFamily family, std::string name) {
  std::shared_ptr<py::function> function(new py::function(std::move(f)), [](py::function* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
  return [function, family, name](std::span<const Eigen::Vector2d> hypotheses, int budget, Rng& rng) -> localization::ExternalPayload {
    py::gil_scoped_acquire gil;
    const std::size_t n = hypotheses.size();
    py::array_t<double> particles = matrix(n, 2);
    std::memcpy(particles.mutable_data(), hypotheses.data(), n * sizeof(Eigen::Vector2d));  // two doubles each, packed
    py::array_t<double> weights(static_cast<py::ssize_t>(n));
    std::fill_n(weights.mutable_data(), n, 1.0 / static_cast<double>(n));
    py::object stream = py::cast(PyRng{rng});
    const auto fail = [&](const std::string& problem) { return localization::ExternalMethodError(name, problem); };
    py::object result;
    try {
      result = (*function)(particles, weights, budget, stream);
    } catch (py::error_already_set& e) {
      throw fail(e.what());
    }
    rng = stream.cast<PyRng&>().rng;
    if (family == localization::ExternalFamily::kPoints) {
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
      PyErr_Clear();
      if (!a || a.ndim() != 2 || a.shape(1) != 2) {
        throw fail("expected an (K, 2) array of points" +
                   (a ? ", got shape " + shape_text(a) : ", got " + std::string(py::str(result.get_type()))));
      }
      localization::PointPayload out;
      out.points.resize(static_cast<std::size_t>(a.shape(0)));
      for (py::ssize_t i = 0; i < a.shape(0); ++i)
        out.points[i] = Eigen::Vector2f(static_cast<float>(a.at(i, 0)), static_cast<float>(a.at(i, 1)));
      return out;
    }
    // A mixture: (weights (K,), means (K, 2), covariances (K, 2, 2)).
    const py::tuple parts = py::isinstance<py::tuple>(result) ? result.cast<py::tuple>() : py::tuple();
    if (parts.size() != 3) throw fail("expected a tuple (weights, means, covariances)");
    using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
    const Array w = Array::ensure(parts[0]), m = Array::ensure(parts[1]), c = Array::ensure(parts[2]);
    PyErr_Clear();
    if (!w || !m || !c || w.ndim() != 1 || m.ndim() != 2 || m.shape(1) != 2 || c.ndim() != 3 || c.shape(1) != 2 || c.shape(2) != 2 ||
        m.shape(0) != w.shape(0) || c.shape(0) != w.shape(0)) {
      throw fail("expected weights (K,), means (K, 2) and covariances (K, 2, 2)");
    }
    localization::GaussianMixturePayload out;
    out.clusters.resize(static_cast<std::size_t>(w.shape(0)));
    for (py::ssize_t k = 0; k < w.shape(0); ++k) {
      const double xy = c.at(k, 0, 1), yx = c.at(k, 1, 0);
      if (!(std::abs(xy - yx) <= 1e-9 * (std::abs(xy) + std::abs(yx)) || xy == yx)) {
        throw fail("covariance " + std::to_string(k) + " is not symmetric");
      }
      auto& cluster = out.clusters[static_cast<std::size_t>(k)];
      cluster.weight = static_cast<float>(w.at(k));
      cluster.mean_m = Eigen::Vector2f(static_cast<float>(m.at(k, 0)), static_cast<float>(m.at(k, 1)));
      cluster.covariance_m2 = Eigen::Vector3f(static_cast<float>(c.at(k, 0, 0)), static_cast<float>(xy), static_cast<float>(c.at(k, 1, 1)));
    }
    return out;
  };
}

void register_method(const std::string& name, py::function compress, const std::string& family, const std::string& summary) {
  if (family != "points" && family != "mixture") throw py::value_error("family: expected points or mixture, got '" + family + "'");
  const auto f = family == "points" ? localization::ExternalFamily::kPoints : localization::ExternalFamily::kMixture;
  try {
    localization::register_method(name, f, python_compress(std::move(compress), f, name), summary);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

py::array_t<double> filled(py::ssize_t size, const std::function<double()>& draw) {
  if (size < 0) throw py::value_error("size: expected a count >= 0");
  py::array_t<double> out(size);
  for (py::ssize_t i = 0; i < size; ++i) out.mutable_at(i) = draw();
  return out;
}

}  // namespace

py::array_t<double, py::array::c_style> point_array(const py::handle& points, const std::string& what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  PyErr_Clear();
  if (!a) throw py::value_error(what + ": expected an (N, 2) array of points, got " + std::string(py::str(points.get_type())));
  if (a.ndim() != 2 || a.shape(1) != 2 || a.shape(0) == 0) {
    throw py::value_error(what + ": expected an (N, 2) array of points, N >= 1, got shape " + shape_text(a));
  }
  const double* v = a.data();
  for (py::ssize_t i = 0; i < 2 * a.shape(0); ++i) {
    if (!(std::abs(v[i]) <= kMaxCoordinate)) {
      throw py::value_error(what + "[" + std::to_string(i / 2) + ", " + std::to_string(i % 2) +
                            "]: expected a coordinate within +-1e6 m, got " + std::string(py::str(py::float_(v[i]))));
    }
  }
  return a;
}

void add_methods(py::module_& m) {
  m.def("compress", &compress, py::arg("points"), py::arg("weights"), py::arg("method"), py::arg("budget"), py::arg("seed"),
        py::arg("lambda2"));
  m.def("mmd", &mmd, py::arg("a"), py::arg("b"), py::arg("weights_a"), py::arg("weights_b"), py::arg("lambda2"));
  m.def("register_method", &register_method, py::arg("name"), py::arg("compress"), py::arg("family"), py::arg("summary"));
  m.def("methods", [] {
    std::vector<std::string> out;
    for (const auto id : MethodId::all()) out.emplace_back(id.name());
    return out;
  });
  py::class_<PyRng>(
      m, "Rng", "The method's own random stream (docs/determinism.md): draw from it, and only from it, for results that the seed decides.")
      .def(py::init([](std::uint64_t seed) { return PyRng{Rng(seed)}; }), py::arg("seed"))
      .def(
          "bits", [](PyRng& r) { return r.rng(); }, "a uniform 64-bit integer")
      .def(
          "uniform", [](PyRng& r, double lo, double hi) { return r.rng.uniform(lo, hi); }, py::arg("lo") = 0.0, py::arg("hi") = 1.0,
          "a uniform float in [lo, hi)")
      .def(
          "integers",
          [](PyRng& r, std::uint64_t n) {
            if (n == 0) throw py::value_error("n: expected n >= 1");
            return r.rng.uniform_index(n);
          },
          py::arg("n"), "a uniform integer in [0, n), without modulo bias")
      .def(
          "normal", [](PyRng& r, double mean, double stddev) { return r.rng.normal(mean, stddev); }, py::arg("mean") = 0.0,
          py::arg("stddev") = 1.0, "a normal sample")
      .def(
          "random", [](PyRng& r, py::ssize_t size) { return filled(size, [&] { return r.rng.uniform01(); }); }, py::arg("size"),
          "an array of uniform floats in [0, 1)")
      .def(
          "standard_normal",
          [](PyRng& r, py::ssize_t size) {
            if (size < 0) throw py::value_error("size: expected a count >= 0");
            py::array_t<double> out(size);
            r.rng.normals(std::span<double>(out.mutable_data(), static_cast<std::size_t>(size)));
            return out;
          },
          py::arg("size"), "an array of standard normal samples");
}

}  // namespace cmcl::python
