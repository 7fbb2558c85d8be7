// fk_module.cpp -- Python bindings (pybind11) of the native forward-kinematics engine.
//
// The pin.Model is taken from Pinocchio's own Python object (boost.python's converter
// registry, which pinocchio's bindings fill) and copied, so the engine sees exactly the
// model rsrkit built, joint replacements included. Frame placements go back as pin.SE3
// objects through the same registry. Solves release the GIL: threads run batches in
// parallel, each with its own Workspace. What the engine holds fixed comes as an
// EngineSpec (typed fields, below); a family's compiled prediction arrives in it as the
// capsule of predictor.hpp, so that nothing here knows any family.
#include "fk_engine.hpp"
#include "engine_abi.hpp"
#include "predictor.hpp"

// boost.python after Pinocchio (its MPL configuration must come first).
#include <boost/python/extract.hpp>
#include <boost/python/object.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>

namespace py = pybind11;
using namespace rsrkit_native;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

const double *data_of(const std::optional<Array> &a, py::ssize_t size, const char *name) {
  if (!a) return nullptr;
  if (a->size() != size)
    throw std::invalid_argument(std::string(name) + " has " + std::to_string(a->size()) +
                                " entries, expected " + std::to_string(size));
  return a->data();
}

py::array_t<double> copy_vector(const VectorXd &v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> copy_matrix(const MatrixXd &m) {
  py::array_t<double> a({m.rows(), m.cols()});
  Eigen::Map<RowMatrixXd>(a.mutable_data(), m.rows(), m.cols()) = m;
  return a;
}

// ---------------------------------------------------------------- EngineSpec
// The engine's fixed data as Python builds it (native/__init__.py, _spec): one typed
// attribute per Spec member, all given by keyword at construction. A name it does not
// know, a field left out or a value of the wrong type is a TypeError naming the field.
struct PySpec {
  Spec spec;
  py::object predictor = py::none();  // the family's capsule (predictor.hpp): kept alive
};

[[noreturn]] void wrong(const std::string &field, const std::string &expected, py::handle got) {
  throw py::type_error("EngineSpec." + field + ": expected " + expected + ", got " +
                       std::string(py::str(py::type::handle_of(got).attr("__name__"))));
}

// Conv<T>: a field's value each way, by type (char: a flag).
template <class T>
struct Conv;

template <>
struct Conv<double> {
  static std::string type() { return "a float"; }
  static double from(py::handle h, const std::string &f) {
    if (PyBool_Check(h.ptr()) || !PyNumber_Check(h.ptr()) || PyComplex_Check(h.ptr()))
      wrong(f, type(), h);
    return h.cast<double>();
  }
  static py::object to(double v) { return py::float_(v); }
};

template <>
struct Conv<bool> {
  static std::string type() { return "a bool"; }
  static bool from(py::handle h, const std::string &f) {
    if (PyBool_Check(h.ptr())) return h.ptr() == Py_True;
    const std::string name = Py_TYPE(h.ptr())->tp_name;  // numpy's bool scalar
    if (name != "numpy.bool" && name != "numpy.bool_") wrong(f, type(), h);
    return h.cast<bool>();
  }
  static py::object to(bool v) { return py::bool_(v); }
};

template <>
struct Conv<char> : Conv<bool> {};

template <class Int>
struct IntConv {
  static std::string type() { return "an int"; }
  static Int from(py::handle h, const std::string &f) {
    if (!PyIndex_Check(h.ptr()) || PyBool_Check(h.ptr())) wrong(f, type(), h);
    return (Int)h.cast<long long>();
  }
  static py::object to(Int v) { return py::int_((long long)v); }
};
template <>
struct Conv<int> : IntConv<int> {};
template <>
struct Conv<Index> : IntConv<Index> {};

template <class T>
struct Conv<std::vector<T>> {
  static std::string type() { return "a sequence, each item " + Conv<T>::type(); }
  static std::vector<T> from(py::handle h, const std::string &f) {
    if (!PySequence_Check(h.ptr()) || PyUnicode_Check(h.ptr())) wrong(f, type(), h);
    std::vector<T> out;
    for (auto item : py::reinterpret_borrow<py::sequence>(h)) out.push_back(Conv<T>::from(item, f));
    return out;
  }
  static py::object to(const std::vector<T> &v) {
    py::list out;
    for (const T &x : v) out.append(Conv<T>::to(x));
    return std::move(out);
  }
};

// A float array of `ndim` dimensions from any array-like of numbers.
Array numbers_of(py::handle h, const std::string &f, int ndim, const std::string &type) {
  if (!py::isinstance<py::array>(h) && !PySequence_Check(h.ptr())) wrong(f, type, h);
  Array a = Array::ensure(h);
  if (!a) PyErr_Clear();
  if (!a || a.ndim() != ndim) wrong(f, type, h);
  return a;
}

template <>
struct Conv<VectorXd> {
  static std::string type() { return "a 1-D float array"; }
  static VectorXd from(py::handle h, const std::string &f) {
    Array a = numbers_of(h, f, 1, type());
    return Eigen::Map<const VectorXd>(a.data(), a.size());
  }
  static py::object to(const VectorXd &v) { return copy_vector(v); }
};

template <>
struct Conv<MatrixXd> {
  static std::string type() { return "a 2-D float array"; }
  static MatrixXd from(py::handle h, const std::string &f) {
    Array a = numbers_of(h, f, 2, type());
    return Eigen::Map<const RowMatrixXd>(a.data(), a.shape(0), a.shape(1));
  }
  static py::object to(const MatrixXd &m) { return copy_matrix(m); }
};

template <>
struct Conv<SE3> {
  static std::string type() { return "a 4 x 4 placement"; }
  static SE3 from(py::handle h, const std::string &f) {
    Array a = numbers_of(h, f, 2, type());
    if (a.shape(0) != 4 || a.shape(1) != 4) wrong(f, type(), h);
    Eigen::Matrix4d m = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(a.data());
    return SE3(m);
  }
  static py::object to(const SE3 &M) { return copy_matrix(M.toHomogeneousMatrix()); }
};

// Loops, couplings and blocks travel as tuples of their members, in order.
py::tuple members(py::handle h, Py_ssize_t n, const std::string &f, const std::string &type) {
  if (!PyTuple_Check(h.ptr()) || PyTuple_GET_SIZE(h.ptr()) != n) wrong(f, type, h);
  return py::reinterpret_borrow<py::tuple>(h);
}

template <>
struct Conv<Loop> {
  static std::string type() { return "(joint_a, placement_a, joint_b, placement_b, six)"; }
  static Loop from(py::handle h, const std::string &f) {
    const py::tuple t = members(h, 5, f, type());
    return Loop{Conv<int>::from(t[0], f), Conv<int>::from(t[2], f), Conv<SE3>::from(t[1], f),
                Conv<SE3>::from(t[3], f), Conv<bool>::from(t[4], f)};
  }
  static py::object to(const Loop &l) {
    return py::make_tuple(l.joint_a, Conv<SE3>::to(l.placement_a), l.joint_b,
                          Conv<SE3>::to(l.placement_b), l.six);
  }
};

template <>
struct Conv<Coupling> {
  static std::string type() {
    return "(follower_q, follower_v, leader_q, leader_v, multiplier, offset)";
  }
  static Coupling from(py::handle h, const std::string &f) {
    const py::tuple t = members(h, 6, f, type());
    return Coupling{Conv<Index>::from(t[0], f),  Conv<Index>::from(t[1], f),
                    Conv<Index>::from(t[2], f),  Conv<Index>::from(t[3], f),
                    Conv<double>::from(t[4], f), Conv<double>::from(t[5], f)};
  }
  static py::object to(const Coupling &c) {
    return py::make_tuple((long long)c.follower_q, (long long)c.follower_v,
                          (long long)c.leader_q, (long long)c.leader_v, c.multiplier, c.offset);
  }
};

template <>
struct Conv<Block> {
  static std::string type() { return "(rows, columns)"; }
  static Block from(py::handle h, const std::string &f) {
    const py::tuple t = members(h, 2, f, type());
    return Block{Conv<IndexVector>::from(t[0], f), Conv<IndexVector>::from(t[1], f)};
  }
  static py::object to(const Block &b) {
    return py::make_tuple(Conv<IndexVector>::to(b.rows), Conv<IndexVector>::to(b.cols));
  }
};

// A family's predictor: the PyCapsule of predictor.hpp, its name and version checked.
const rsrkit_predictor *predictor_of(py::handle h) {
  if (!PyCapsule_CheckExact(h.ptr()))
    wrong("predictor", "None or a PyCapsule named " RSRKIT_PREDICTOR_CAPSULE, h);
  const char *name = PyCapsule_GetName(h.ptr());
  if (name == nullptr || std::string(name) != RSRKIT_PREDICTOR_CAPSULE)
    throw py::type_error("EngineSpec.predictor: a capsule named '" +
                         std::string(name ? name : "") + "', expected " +
                         RSRKIT_PREDICTOR_CAPSULE);
  const auto *p = static_cast<const rsrkit_predictor *>(
      PyCapsule_GetPointer(h.ptr(), RSRKIT_PREDICTOR_CAPSULE));
  if (p == nullptr) throw py::error_already_set();
  if (p->version != RSRKIT_PREDICTOR_VERSION)
    throw py::type_error("EngineSpec.predictor: predictor interface version " +
                         std::to_string(p->version) + ", the engine's is " +
                         std::to_string(RSRKIT_PREDICTOR_VERSION) +
                         ": rebuild rsrkit's compiled modules together");
  return p;
}

struct Field {
  std::string name;
  std::function<void(PySpec &, py::handle)> set;
  std::function<py::object(const PySpec &)> get;
};

template <class T>
Field field(const char *name, T Spec::*member) {
  const std::string n = name;
  return {n, [member, n](PySpec &s, py::handle h) { s.spec.*member = Conv<T>::from(h, n); },
          [member](const PySpec &s) { return Conv<T>::to(s.spec.*member); }};
}

// Every field of EngineSpec: the members of fk_engine.hpp's Spec, in its order.
const std::vector<Field> &spec_fields() {
  static const std::vector<Field> fields = {
      field("loops", &Spec::loops),
      field("couplings", &Spec::couplings),
      field("motor_q", &Spec::motor_q),
      field("motor_v", &Spec::motor_v),
      field("motor_continuous", &Spec::motor_continuous),
      field("motor_units", &Spec::motor_units),
      field("motor_lo", &Spec::motor_lo),
      field("motor_hi", &Spec::motor_hi),
      field("motor_limited", &Spec::motor_limited),
      field("motor_bound", &Spec::motor_bound),
      field("limit_slack", &Spec::limit_slack),
      field("passive_v", &Spec::passive_v),
      field("blocks", &Spec::blocks),
      field("square", &Spec::square),
      field("rank", &Spec::rank),
      field("scale", &Spec::scale),
      field("wrap_q", &Spec::wrap_q),
      field("wrap_v", &Spec::wrap_v),
      field("wrap_lo", &Spec::wrap_lo),
      field("singular_rcond", &Spec::singular_rcond),
      field("limit_q", &Spec::limit_q),
      field("limit_lo", &Spec::limit_lo),
      field("limit_hi", &Spec::limit_hi),
      field("respect_limits", &Spec::respect_limits),
      field("velocity_units", &Spec::velocity_units),
      field("has_mode_test", &Spec::has_mode_test),
      field("mode_a", &Spec::mode_a),
      field("mode_b", &Spec::mode_b),
      field("mode_cos", &Spec::mode_cos),
      field("branch_sign", &Spec::branch_sign),
      field("q_home", &Spec::q_home),
      field("home_tangent", &Spec::home_tangent),
      field("home_sign", &Spec::home_sign),
      field("orientation_ut", &Spec::orientation_ut),
      field("orientation_v", &Spec::orientation_v),
      {"predictor",
       [](PySpec &s, py::handle h) {
         s.spec.predictor = h.is_none() ? nullptr : predictor_of(h);
         s.predictor = py::reinterpret_borrow<py::object>(h);
       },
       [](const PySpec &s) { return s.predictor; }},
  };
  return fields;
}

PySpec make_spec(const py::kwargs &given) {
  const auto &fields = spec_fields();
  PySpec s;
  std::vector<char> seen(fields.size(), 0);
  for (const auto &item : given) {
    const std::string name = py::str(item.first);
    size_t k = 0;
    while (k < fields.size() && fields[k].name != name) ++k;
    if (k == fields.size()) throw py::type_error("EngineSpec has no field '" + name + "'");
    fields[k].set(s, item.second);
    seen[k] = 1;
  }
  std::string missing;
  for (size_t k = 0; k < fields.size(); ++k)
    if (!seen[k]) missing += (missing.empty() ? "" : ", ") + fields[k].name;
  if (!missing.empty()) throw py::type_error("EngineSpec misses the field(s) " + missing);
  return s;
}

py::object to_python(const SE3 &M) {
  boost::python::object o(M);  // pin.SE3, through Pinocchio's registered converter
  return py::reinterpret_steal<py::object>(boost::python::incref(o.ptr()));
}

std::vector<Index> frame_ids(const Engine &e, const std::vector<long long> &frames) {
  std::vector<Index> out;
  for (long long f : frames) {
    if (f < 0 || f >= (long long)e.model.nframes)
      throw std::invalid_argument("frame id outside the model");
    out.push_back((Index)f);
  }
  return out;
}

// The engine as Python holds it: with the names a ForwardSolution carries.
struct PyEngine : Engine {
  py::tuple modes;          // mode code -> name
  py::int_ idle;            // passive freedoms the motors do not fix
  py::tuple default_names;  // the mechanism's end effectors ...
  std::vector<Index> default_ids;  // ... and their frame ids
  // The last `result` argument of solve, parsed (guarded by the mutex).
  py::object result, result_class;
  std::vector<std::pair<py::object, std::vector<Index>>> groups;
  // The answer's __dict__ keys in order, each None: every answer starts as its copy, sized
  // for all its fields (filled key by key, a new dict grew twice: ~4k instructions a call).
  py::dict fields;
  py::object predictor;  // the capsule that owns spec.predictor
  // Batch workspaces kept between calls (take_workspaces).
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<Workspace>> pool;
  PyEngine(const Model &model, const PySpec &spec, py::tuple modes_, py::int_ idle_,
           py::tuple names, const std::vector<long long> &ids)
      : Engine(model, spec.spec), modes(std::move(modes_)), idle(std::move(idle_)),
        default_names(std::move(names)), predictor(spec.predictor) {
    default_ids = frame_ids(*this, ids);
    if ((size_t)default_names.size() != default_ids.size())
      throw std::invalid_argument("names and frames differ");
  }
};

// A float64 vector of exactly `size` entries from any array-like (nullptr: refused, or
// None when allowed); `keep` holds the converted array alive.
const double *numbers(py::handle h, Index size, py::object &keep) {
  if (h.is_none()) return nullptr;
  Array a = Array::ensure(h);  // the same array when it already is one (else a copy)
  if (!a) throw std::invalid_argument("not an array of numbers");
  if (a.size() != size) throw std::invalid_argument("an array of the wrong size");
  keep = a;
  return a.data();
}

PyObject *interned(const char *name) {
  PyObject *s = PyUnicode_InternFromString(name);
  if (s == nullptr) throw py::error_already_set();
  return s;  // kept for the life of the module
}

// A refused call's attempts as Python words them (forward.py's _engine_refusal): (total
// iterations, continuations started, attempts), each attempt (q, gap, angle, iterations,
// converged, mode, within limits, rcond, sign, problem, branch guard, moved, span, end,
// from home, s, at target): Judged and Attempt's fields, the mode by name.
py::object refusal(const PyEngine &e, const Workspace &w) {
  py::list attempts;
  for (const Attempt &a : w.attempts) {
    const Judged &j = a.judged;
    attempts.append(py::make_tuple(
        copy_vector(a.q), j.gap, j.angle, j.iterations, j.converged, e.modes[(size_t)j.mode],
        j.within, j.rcond, j.sign, j.problem, j.branch, j.moved, j.span, a.end, a.from_home,
        a.s, a.at_target));
  }
  return py::make_tuple(w.out.iterations, w.origins, attempts);
}

// One call on the engine's shared workspace (mutex-guarded, GIL released while solving).
// start: None (home), a configuration (kind 1) or a ForwardSolution (kind 2, its q, tangent,
// sign and predictor state); frames: None (the end effectors) or (names, ids); result:
// (class, groups), groups ((field, frame ids), ...) naming extra fields that hold tuples
// of placements (e.g. a family's platforms). Returns the status (an int) when Python must
// take over, the refusal's attempts (refusal()) when Python can word it from them, else an
// instance of the class holding every field (its __dict__, built here: the dataclass
// __init__ would only assign them again).
py::object solve(PyEngine &e, py::handle motors, py::handle start, int kind, py::handle guess,
                 bool predict, int requested, double tol_angle, int max_iter,
                 bool check_singularity, py::handle frames, py::handle result) {
  static PyObject *k_q = interned("q"), *k_motors = interned("motors"),
                  *k_frames = interned("frames"), *k_residual = interned("residual"),
                  *k_iterations = interned("iterations"), *k_converged = interned("converged"),
                  *k_mode = interned("mode"), *k_within = interned("within_limits"),
                  *k_rcond = interned("rcond"), *k_tangent = interned("tangent"),
                  *k_idle = interned("idle"), *k_reason = interned("reason"),
                  *k_sign = interned("sign"), *k_step = interned("last_step"),
                  *k_corr = interned("last_correction"), *empty = interned("");
  if (max_iter < 1) return py::int_((int)BAD_INPUT);
  py::object keep_m, keep_q, keep_t, keep_s, keep_c, keep_g;
  Request r;
  const bool warm = kind == 2;
  try {
    r.motors = numbers(motors, e.nm, keep_m);
    if (r.motors == nullptr) return py::int_((int)BAD_INPUT);
    if (kind == 1) {
      r.start_q = numbers(start, e.nq, keep_q);
    } else if (warm) {  // the fields of a ForwardSolution
      PyObject *got = PyObject_GenericGetDict(start.ptr(), nullptr);
      if (got == nullptr) {
        PyErr_Clear();
        return py::int_((int)BAD_INPUT);
      }
      const py::object dict = py::reinterpret_steal<py::object>(got);
      PyObject *d = dict.ptr();
      auto field = [d](PyObject *key) {
        PyObject *v = PyDict_GetItem(d, key);  // borrowed
        if (v == nullptr) throw std::invalid_argument("not a forward solution");
        return py::handle(v);
      };
      r.start_q = numbers(field(k_q), e.nq, keep_q);
      r.start_tangent = numbers(field(k_tangent), e.nv * e.nm, keep_t);
      r.start_sign = field(k_sign).cast<int>();
      r.last_step = numbers(field(k_step), e.nm, keep_s);
      r.last_correction = numbers(field(k_corr), e.nv, keep_c);
      if (r.start_q == nullptr || r.start_tangent == nullptr) return py::int_((int)BAD_INPUT);
    }
    r.guess = numbers(guess, e.nq, keep_g);
  } catch (const std::invalid_argument &) {
    return py::int_((int)BAD_INPUT);
  } catch (const py::cast_error &) {
    return py::int_((int)BAD_INPUT);
  }
  r.predict = predict;
  r.requested = requested;
  r.tol_length = tol_angle * e.spec.scale;
  r.tol_angle = tol_angle;
  r.max_iter = max_iter;
  r.check_singularity = check_singularity;
  r.keep_correction = warm;
  r.record_attempts = true;
  // The frames asked for, then each group's (placements computed once per frame id).
  py::tuple names = e.default_names;
  std::vector<Index> ids_storage;
  const std::vector<Index> *ids = &e.default_ids;
  if (!frames.is_none()) {
    py::tuple t = py::reinterpret_borrow<py::tuple>(frames);
    names = t[0].cast<py::tuple>();
    ids_storage = frame_ids(e, t[1].cast<std::vector<long long>>());
    ids = &ids_storage;
    if ((size_t)names.size() != ids->size()) throw std::invalid_argument("names and frames differ");
  }
  // The lock is held until the answer is copied out of the shared workspace (threads
  // waiting for it have released the GIL).
  std::unique_lock<std::mutex> lock(e.mutex, std::defer_lock);
  int status;
  {
    py::gil_scoped_release release;
    lock.lock();
    status = e.solve(e.shared, r);
  }
  Workspace &w = e.shared;
  if (status != OK) return w.attempts.empty() ? py::object(py::int_(status)) : refusal(e, w);
  if (result.ptr() != e.result.ptr()) {  // a new (class, groups): checked once (under the lock)
    py::tuple rt = py::reinterpret_borrow<py::tuple>(result);
    if (rt.size() != 2 || !PyType_Check(rt[0].ptr()))
      throw std::invalid_argument("result must be (class, groups)");
    std::vector<std::pair<py::object, std::vector<Index>>> groups;
    for (const auto &g : rt[1].cast<py::tuple>()) {
      py::tuple gt = g.cast<py::tuple>();
      groups.emplace_back(gt[0], frame_ids(e, gt[1].cast<std::vector<long long>>()));
    }
    e.groups = std::move(groups);
    e.result_class = rt[0];
    e.result = py::reinterpret_borrow<py::object>(result);
    py::dict fields;
    for (PyObject *key : {k_q, k_motors, k_frames, k_residual, k_iterations, k_converged,
                          k_mode, k_within, k_rcond, k_tangent, k_idle, k_reason, k_sign,
                          k_step, k_corr})
      if (PyDict_SetItem(fields.ptr(), key, Py_None) != 0) throw py::error_already_set();
    for (const auto &g : e.groups)
      if (PyDict_SetItem(fields.ptr(), g.first.ptr(), Py_None) != 0) throw py::error_already_set();
    e.fields = std::move(fields);
  }
  std::vector<py::object> placed_objects;  // one pin.SE3 per distinct frame id
  std::vector<Index> placed_ids;
  auto placement_of = [&](Index f) -> py::object {
    for (size_t i = 0; i < placed_ids.size(); ++i)
      if (placed_ids[i] == f) return placed_objects[i];
    placed_ids.push_back(f);
    placed_objects.push_back(to_python(e.frame_placement(w, f)));
    return placed_objects.back();
  };
  py::dict placed;
  for (size_t k = 0; k < ids->size(); ++k) placed[names[k]] = placement_of((*ids)[k]);
  PyObject *o = PyDict_Copy(e.fields.ptr());
  if (o == nullptr) throw py::error_already_set();
  const py::object out = py::reinterpret_steal<py::object>(o);
  auto set = [o](PyObject *key, py::object value) {
    if (PyDict_SetItem(o, key, value.ptr()) != 0) throw py::error_already_set();
  };
  set(k_q, copy_vector(w.q));
  set(k_motors, copy_vector(w.target));
  set(k_frames, placed);
  set(k_residual, py::float_(w.out.residual()));
  set(k_iterations, py::int_(w.out.iterations));
  set(k_converged, py::bool_(true));
  set(k_mode, e.modes[(size_t)w.out.mode]);
  set(k_within, py::bool_(w.out.within));
  set(k_rcond, py::float_(w.out.rcond));
  set(k_tangent, copy_matrix(w.tangent));
  set(k_idle, e.idle);
  set(k_reason, py::reinterpret_borrow<py::object>(empty));
  set(k_sign, py::int_(w.out.sign));
  if (warm) {
    set(k_step, copy_vector(w.out_step));
    set(k_corr, copy_vector(w.out_correction));
  } else {
    set(k_step, py::none());
    set(k_corr, py::none());
  }
  for (const auto &g : e.groups) {
    py::tuple values(g.second.size());
    for (size_t i = 0; i < g.second.size(); ++i) values[i] = placement_of(g.second[i]);
    if (PyDict_SetItem(o, g.first.ptr(), values.ptr()) != 0) throw py::error_already_set();
  }
  // object.__new__(cls) with this __dict__ (a frozen dataclass: no __setattr__).
  PyTypeObject *cls = (PyTypeObject *)e.result_class.ptr();
  static PyObject *no_args = PyTuple_New(0);
  PyObject *instance = PyBaseObject_Type.tp_new(cls, no_args, nullptr);
  if (instance == nullptr) throw py::error_already_set();
  py::object solution = py::reinterpret_steal<py::object>(instance);
  if (PyObject_GenericSetDict(instance, o, nullptr) != 0) throw py::error_already_set();
  return solution;
}

// A batch's threads: at most kMaxThreads, each on a Workspace of the engine's pool (a
// Workspace, Pinocchio's Data and every buffer, costs ~20 us to build, a row ~5 us to
// solve); the pool keeps up to kPoolHeld between calls. Workers take kRowsPerTake rows at
// a time from a shared counter; a thread (~30 us to start) gets kRowsPerThread rows or
// more.
constexpr py::ssize_t kMaxThreads = 64;
constexpr py::ssize_t kRowsPerThread = 16;
constexpr size_t kPoolHeld = 8;
constexpr py::ssize_t kRowsPerTake = 4;

std::vector<std::unique_ptr<Workspace>> take_workspaces(PyEngine &e, int count) {
  std::vector<std::unique_ptr<Workspace>> out;
  {
    std::lock_guard<std::mutex> lock(e.pool_mutex);
    while ((int)out.size() < count && !e.pool.empty()) {
      out.push_back(std::move(e.pool.back()));
      e.pool.pop_back();
    }
  }
  while ((int)out.size() < count) {
    out.push_back(std::make_unique<Workspace>(e.model));
    e.prepare(*out.back());
  }
  return out;
}

// work(workspace) on every workspace at once: the calling thread takes the first, one
// std::thread each of the others (as many as the system starts: the work is shared out
// by `work` itself, so fewer threads only take longer); the first exception any of them
// throws is rethrown once all have joined.
template <class Work>
void run_workers(std::vector<std::unique_ptr<Workspace>> &ws, const Work &work) {
  std::vector<std::exception_ptr> failed(ws.size());
  auto guarded = [&](size_t t) {
    try {
      work(*ws[t]);
    } catch (...) {
      failed[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(ws.size());
  for (size_t t = 1; t < ws.size(); ++t) {
    try {
      pool.emplace_back(guarded, t);
    } catch (const std::system_error &) {  // no more threads: the started ones and this do it
      break;
    }
  }
  guarded(0);
  for (auto &worker : pool) worker.join();
  for (auto &f : failed)
    if (f) std::rethrow_exception(f);
}

// Rows [first, last) in one call, on workspaces of its own (Python threads may call it
// concurrently). warm: each row starts from the previous row's answer, on one thread, and
// the call stops at the first row that leaves the happy path (its index is returned with
// the chain's state, so that Python can solve that row and resume). Independent rows all
// start from the given start (or guesses[i]) and are spread over `threads` threads, the
// GIL released; failed rows are marked and the call goes on.
py::tuple solve_batch(PyEngine &e, const Array &motors, const std::optional<Array> &start_q,
                      const std::optional<Array> &start_tangent, int start_sign,
                      const std::optional<Array> &last_step,
                      const std::optional<Array> &last_correction,
                      const std::optional<Array> &guesses, bool predict, bool warm,
                      int requested,
                      double tol_length, double tol_angle, int max_iter,
                      bool check_singularity, const std::vector<long long> &frames,
                      py::array_t<double, py::array::c_style> q_out,
                      py::array_t<double, py::array::c_style> residual_out,
                      py::array_t<int, py::array::c_style> iterations_out,
                      py::array_t<int, py::array::c_style> status_out,
                      py::array_t<int, py::array::c_style> mode_out,
                      py::array_t<bool, py::array::c_style> within_out,
                      py::array_t<double, py::array::c_style> rcond_out,
                      py::array_t<double, py::array::c_style> positions_out,
                      py::array_t<double, py::array::c_style> rotations_out,
                      std::optional<py::array_t<double, py::array::c_style>> tangent_out,
                      py::ssize_t first, py::ssize_t last, py::ssize_t threads) {
  if (motors.ndim() != 2 || motors.shape(1) != e.nm)
    throw std::invalid_argument("motors must be (rows, motors)");
  const py::ssize_t n = motors.shape(0);
  if (first < 0 || last > n || first > last) throw std::invalid_argument("bad row range");
  const std::vector<Index> ids = frame_ids(e, frames);
  const py::ssize_t k = (py::ssize_t)ids.size();
  auto need = [n](const py::array &a, py::ssize_t per_row, const char *name) {
    if (a.size() != n * per_row)
      throw std::invalid_argument(std::string(name) + " has the wrong size");
  };
  need(q_out, e.nq, "q_out");
  need(residual_out, 1, "residual_out");
  need(iterations_out, 1, "iterations_out");
  need(status_out, 1, "status_out");
  need(mode_out, 1, "mode_out");
  need(within_out, 1, "within_out");
  need(rcond_out, 1, "rcond_out");
  need(positions_out, k * 3, "positions_out");
  need(rotations_out, k * 9, "rotations_out");
  if (tangent_out) need(*tangent_out, e.nv * e.nm, "tangent_out");
  if (guesses) need(*guesses, e.nq, "guesses");
  const double *start = data_of(start_q, e.nq, "start_q");
  const double *tangent0 = data_of(start_tangent, e.nv * e.nm, "start_tangent");
  const double *step0 = data_of(last_step, e.nm, "last_step");
  const double *corr0 = data_of(last_correction, e.nv, "last_correction");
  double *Q = q_out.mutable_data();
  double *res = residual_out.mutable_data();
  int *its = iterations_out.mutable_data();
  int *st = status_out.mutable_data();
  int *md = mode_out.mutable_data();
  bool *wi = within_out.mutable_data();
  double *rc = rcond_out.mutable_data();
  double *P = positions_out.mutable_data();  // (rows, frames, 3)
  double *R = rotations_out.mutable_data();  // (rows, frames, 3, 3)
  double *TT = tangent_out ? tangent_out->mutable_data() : nullptr;
  const double *M = motors.data();
  const double *G = guesses ? guesses->data() : nullptr;

  // Each thread solves on a workspace of the pool (or a new one); the pool keeps what
  // the call took, up to kPoolHeld.
  const py::ssize_t useful = std::max<py::ssize_t>(1, (last - first) / kRowsPerThread);
  const int workers =
      warm ? 1 : (int)std::clamp<py::ssize_t>(std::min(threads, useful), 1, kMaxThreads);
  std::vector<std::unique_ptr<Workspace>> taken = take_workspaces(e, workers);
  struct GiveBack {  // to the pool however the call ends
    PyEngine &e;
    std::vector<std::unique_ptr<Workspace>> &ws;
    ~GiveBack() {
      std::lock_guard<std::mutex> lock(e.pool_mutex);
      for (auto &w : ws)
        if (e.pool.size() < kPoolHeld) e.pool.push_back(std::move(w));
    }
  } give_back{e, taken};

  VectorXd chain_q(e.nq), chain_step(e.nm), chain_corr(e.nv);
  RowMatrixXd chain_T(e.nv, e.nm);
  int chain_sign = start_sign;
  bool chained = false;  // the chain's state comes from a row solved here
  py::ssize_t stop = last;

  // Row i from the call's start (or its guess), or, warm, from the chain's state; writes
  // the row's outputs and returns its status.
  auto solve_row = [&](Workspace &w, py::ssize_t i, const Request &from) {
    Request r = from;
    r.motors = M + i * e.nm;
    if (G && !chained) r.guess = G + i * e.nq;  // (a warm chain has no guesses)
    const int status = e.solve(w, r);
    st[i] = status;
    its[i] = w.out.iterations;
    // A failed row keeps its last attempt's iterate and checks (batch.py reports them).
    Eigen::Map<VectorXd>(Q + i * e.nq, e.nq) = w.q;
    res[i] = w.out.residual();
    md[i] = w.out.mode;
    wi[i] = w.out.within;
    rc[i] = w.out.rcond;
    if (status != OK) return status;
    for (py::ssize_t f = 0; f < k; ++f) {
      const SE3 &X = e.frame_placement(w, ids[(size_t)f]);
      Eigen::Map<Eigen::Vector3d>(P + (i * k + f) * 3) = X.translation();
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R + (i * k + f) * 9) = X.rotation();
    }
    if (TT) Eigen::Map<RowMatrixXd>(TT + i * e.nv * e.nm, e.nv, e.nm) = w.tangent;
    return status;
  };
  // Where a row starts: the call's start, or a warm chain's last answer.
  auto start_from = [](Request &r, const double *q, const double *tangent, int sign,
                       const double *step, const double *correction) {
    r.start_q = q;
    r.start_tangent = tangent;
    r.start_sign = sign;
    r.last_step = step;
    r.last_correction = correction;
  };
  Request given;
  given.requested = requested;
  given.tol_length = tol_length;
  given.tol_angle = tol_angle;
  given.max_iter = max_iter;
  given.check_singularity = check_singularity;
  given.keep_correction = warm;
  given.predict = predict;
  given.answer_tangent = warm || TT != nullptr;  // the chain starts from it, or it is returned
  start_from(given, start, tangent0, start_sign, step0, corr0);

  if (warm) {
    py::gil_scoped_release release;
    Workspace &w = *taken[0];
    Request from = given;
    for (py::ssize_t i = first; i < last; ++i) {
      if (solve_row(w, i, from) != OK) {
        stop = i;
        break;
      }
      chain_q = w.q;
      chain_T = w.tangent;
      chain_sign = w.out.sign;
      chain_step = w.out_step;
      chain_corr = w.out_correction;
      chained = true;
      start_from(from, chain_q.data(), chain_T.data(), chain_sign, chain_step.data(),
                 chain_corr.data());
    }
  } else {
    // Independent rows: every worker takes the next kRowsPerTake rows until none is left,
    // so that a slow row (a continuation, a damped solve) holds up one worker only.
    py::gil_scoped_release release;
    std::atomic<py::ssize_t> next{first};
    auto work = [&](Workspace &w) {
      for (;;) {
        const py::ssize_t a = next.fetch_add(kRowsPerTake, std::memory_order_relaxed);
        if (a >= last) return;
        for (py::ssize_t i = a; i < std::min(last, a + kRowsPerTake); ++i) solve_row(w, i, given);
      }
    };
    run_workers(taken, work);
  }
  if (!chained) return py::make_tuple(stop, py::none());
  RowMatrixXd Tc = chain_T;
  py::array_t<double> T({e.nv, e.nm});
  std::copy(Tc.data(), Tc.data() + Tc.size(), T.mutable_data());
  return py::make_tuple(stop, py::make_tuple(copy_vector(chain_q), T, chain_sign,
                                             copy_vector(chain_step), copy_vector(chain_corr)));
}

}  // namespace

PYBIND11_MODULE(_fk_engine, m) {
  m.doc() = "rsrkit's native forward-kinematics engine (see rsrkit.core.solve.native)";
  m.attr("PINOCCHIO_VERSION") = PINOCCHIO_VERSION;
  m.attr("EIGEN_VERSION") = std::to_string(EIGEN_WORLD_VERSION) + "." +
                            std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION);
  m.attr("ABI") = RSRKIT_FK_ENGINE_ABI;  // engine_abi.hpp
  auto spec_class = py::class_<PySpec>(m, "EngineSpec", R"(What the engine holds fixed for one mechanism: loops, couplings, motors,
passive structure, limits, mode test, home and a family's compiled predictor (a
PyCapsule of predictor.hpp, or None). Every field is given by keyword; a field that is
unknown, left out or of the wrong type raises TypeError.)");
  spec_class.def(py::init(&make_spec));
  py::tuple names(spec_fields().size());
  for (size_t k = 0; k < spec_fields().size(); ++k) {
    const Field &f = spec_fields()[k];
    names[k] = py::str(f.name);
    spec_class.def_property(
        f.name.c_str(), [get = f.get](const PySpec &s) { return get(s); },
        [set = f.set](PySpec &s, py::handle h) { set(s, h); });
  }
  spec_class.attr("FIELDS") = names;
  py::class_<PyEngine, std::shared_ptr<PyEngine>>(m, "Engine")
      .def(py::init([](py::handle model, const PySpec &spec, py::tuple modes, py::int_ idle,
                       py::tuple names, const std::vector<long long> &ids) {
             boost::python::extract<const Model &> ex(model.ptr());
             if (!ex.check()) throw std::invalid_argument("model must be a pin.Model");
             auto e = std::make_shared<PyEngine>(ex(), spec, modes, idle, names, ids);
             if ((size_t)modes.size() < (e->spec.has_mode_test ? 3 : 1))
               throw std::invalid_argument("modes must name every mode code");
             return e;
           }),
           py::arg("model"), py::arg("spec"), py::arg("modes"), py::arg("idle"),
           py::arg("names"), py::arg("frames"))
      .def_readonly("nq", &Engine::nq)
      .def_readonly("nv", &Engine::nv)
      .def_readonly("motors", &Engine::nm)
      .def_readonly("rows", &Engine::rows)
      .def_property_readonly("factorisation", &Engine::factorisation)
      .def("solve", &solve)
      .def("solve_batch", &solve_batch)
      .def(
          "predict",
          [](const PyEngine &e, const Array &motors) -> py::object {
            if (!e.spec.predictor || motors.size() != e.nm) return py::none();
            VectorXd q = e.spec.q_home;
            const rsrkit_predictor &p = *e.spec.predictor;
            if (!p.predict(p.context, motors.data(), q.data())) return py::none();
            return copy_vector(q);
          },
          py::arg("motors"), "The family's compiled prediction at these motors, or None.");
}
