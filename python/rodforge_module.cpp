// python/rodforge_module.cpp — the Python module `rodforge` (pybind11): rodforge::Simulation with NumPy arrays,
// name-keyed views of points, bodies, joints and controllers, Python callbacks run each step, and the modes and linear
// models of modal and linearize files as NumPy arrays (python/rodforge.pyi).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "rodforge/analysis.hpp"
#include "rodforge/simulation.hpp"

namespace py = pybind11;
using rodforge::Simulation;

namespace {

py::array_t<double> vector_array(const double* data, py::ssize_t n) { return py::array_t<double>(n, data); }

py::array_t<double> matrix_array(const double* data, py::ssize_t rows, py::ssize_t cols) {
  return py::array_t<double>({rows, cols}, data);
}

// sim.points / sim.bodies / sim.joints / sim.controllers: a read-only mapping by name, each item computed when it is
// asked for.
enum class ViewKind { Points, Bodies, Joints, Controllers };

struct NamedView {
  Simulation* sim;
  ViewKind kind;
  std::vector<std::string> names() const {
    switch (kind) {
      case ViewKind::Points:
        return sim->point_names();
      case ViewKind::Bodies:
        return sim->body_names();
      case ViewKind::Controllers:
        return sim->controller_names();
      case ViewKind::Joints:
        break;
    }
    return sim->joint_names();
  }
  py::object get(const std::string& name) const {
    try {
      if (kind == ViewKind::Joints) return py::cast(sim->joint(name));
      if (kind == ViewKind::Controllers) return py::cast(sim->controller(name));
      return py::cast(kind == ViewKind::Points ? sim->point(name) : sim->body(name));
    } catch (const rodforge::Error& e) {  // the library's message names the nearest; a mapping raises KeyError
      throw py::key_error(e.what());
    }
  }
};

struct NodesView {
  Simulation* sim;
};

// A read-only NumPy view of `n` doubles at `data` with `shape`, kept alive by `owner` (its base: no copy).
py::array owned_view(const double* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array_t<double> a(shape, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

template <rodforge::Matrix rodforge::LinearModel::*field>
py::array linear_matrix(py::object self) {
  const rodforge::Matrix& m = self.cast<const rodforge::LinearModel&>().*field;
  return owned_view(m.data.data(), {m.rows, m.cols}, self);
}

// The library's options from the Python keyword arguments.
rodforge::Options library_options(bool allow_large) {
  rodforge::Options o;
  o.allow_large = allow_large;
  return o;
}

// A model file's tree from Python (dict, list or tuple, str, int, float, bool, None; NumPy arrays and scalars as
// their lists and numbers); a value of another type is a TypeError naming its path, as the reader's messages do.
rodforge::Document to_document(py::handle value, const std::string& path) {
  const auto where = [&] { return "model: " + (path.empty() ? std::string("the document") : path) + ": "; };
  if (value.is_none()) return rodforge::Document();
  if (PyBool_Check(value.ptr())) return rodforge::Document(value.cast<bool>());
  if (PyLong_Check(value.ptr())) {
    const double v = PyLong_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw py::value_error(where() + "the integer " + py::str(value).cast<std::string>() + " is too large");
    }
    return rodforge::Document(v);
  }
  if (PyFloat_Check(value.ptr())) return rodforge::Document(PyFloat_AsDouble(value.ptr()));
  if (PyUnicode_Check(value.ptr())) return rodforge::Document(value.cast<std::string>());
  if (PyDict_Check(value.ptr())) {
    rodforge::Document map = rodforge::Document::map();
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(value)) {
      if (!PyUnicode_Check(k.ptr()))
        throw py::type_error(where() + "a key must be a str, got " + py::repr(k).cast<std::string>() + " (" +
                             Py_TYPE(k.ptr())->tp_name + ")");
      const std::string key = k.cast<std::string>();
      map[key] = to_document(v, path.empty() ? key : path + "." + key);
    }
    return map;
  }
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    rodforge::Document list = rodforge::Document::list();
    size_t i = 0;
    for (const py::handle item : value) list.push_back(to_document(item, path + "[" + std::to_string(i++) + "]"));
    return list;
  }
  if (PyObject_HasAttrString(value.ptr(), "dtype") && PyObject_HasAttrString(value.ptr(), "tolist"))  // NumPy
    return to_document(value.attr("tolist")(), path);
  throw py::type_error(where() + "expected a dict, list, tuple, str, int, float, bool or None, got " +
                       py::repr(value).cast<std::string>() + " (" + Py_TYPE(value.ptr())->tp_name + ")");
}

template <std::vector<double> rodforge::Modes::*field>
py::array modes_vector(py::object self) {
  const std::vector<double>& v = self.cast<const rodforge::Modes&>().*field;
  return owned_view(v.data(), {static_cast<py::ssize_t>(v.size())}, self);
}

}  // namespace

PYBIND11_MODULE(rodforge, m) {
  m.doc() =
      "rodforge: geometrically exact beam and multibody simulations of soft robots, stepped from Python.\n\n"
      "sim = rodforge.Simulation('model.yaml', set={'joints.j1.stiffness': 2.0})\n"
      "# or the same tree built in code: rodforge.Simulation(model={'rigid_bodies': [...], ...})\n"
      "sim.set_input('joint.j1.force', 0.5)\n"
      "sim.run_until(1.0, lambda s: s.set_input('joint.j1.force', -s.joints['j1'].q))\n"
      "print(sim.t, sim.points['arm.end'].position)\n\n"
      "See docs/library.md for the input names and the outputs of run().";
  py::register_exception<rodforge::Error>(m, "Error", PyExc_RuntimeError);

  py::class_<rodforge::FrameState>(m, "Frame", "A frame in world at the current time (copies, NumPy arrays).")
      .def_property_readonly(
          "position", [](const rodforge::FrameState& f) { return vector_array(f.position.data(), 3); },
          "Position of the origin in world [m], shape (3,).")
      .def_property_readonly(
          "rotation", [](const rodforge::FrameState& f) { return matrix_array(f.rotation.data(), 3, 3); },
          "Rotation R_WF, shape (3, 3): its columns are the frame's axes in world.")
      .def_property_readonly(
          "quaternion", [](const rodforge::FrameState& f) { return vector_array(f.quaternion.data(), 4); },
          "The rotation as a unit quaternion [w, x, y, z].")
      .def_property_readonly(
          "velocity", [](const rodforge::FrameState& f) { return vector_array(f.velocity.data(), 3); },
          "Velocity of the origin in world [m/s] (dynamics; 0 at rest).")
      .def_property_readonly(
          "angular_velocity", [](const rodforge::FrameState& f) { return vector_array(f.angular_velocity.data(), 3); },
          "Angular velocity in world [rad/s].")
      .def("__repr__", [](const rodforge::FrameState& f) {
        return "Frame(position=[" + std::to_string(f.position[0]) + ", " + std::to_string(f.position[1]) + ", " +
               std::to_string(f.position[2]) + "])";
      });

  py::class_<rodforge::JointState>(m, "Joint", "A joint at the current time.")
      .def_readonly("name", &rodforge::JointState::name)
      .def_readonly("type", &rodforge::JointState::type, "'revolute', 'prismatic', ...")
      .def_readonly("q", &rodforge::JointState::q,
                    "Coordinate: revolute angle [rad] (continuous past +-pi) or prismatic translation [m]; NaN for "
                    "other types.")
      .def_readonly("q_dot", &rodforge::JointState::q_dot, "Rate of q.")
      .def_readonly("q_ddot", &rodforge::JointState::q_ddot, "Acceleration of q.")
      .def_readonly("drive_force", &rodforge::JointState::drive_force,
                    "The actuator's generalized force on q (driven or force-input joints), else NaN.")
      .def_property_readonly(
          "wrench", [](const rodforge::JointState& j) { return vector_array(j.wrench.data(), 6); },
          "[force; moment] the joint exerts on its child, in the child's joint frame.")
      .def("__repr__", [](const rodforge::JointState& j) {
        return "Joint('" + j.name + "', " + j.type + ", q=" + std::to_string(j.q) + ")";
      });

  py::class_<rodforge::ControllerState>(m, "Controller",
                                        "A model-file controller at its last sample (a row of tables/controllers.csv).")
      .def_readonly("name", &rodforge::ControllerState::name)
      .def_readonly("input", &rodforge::ControllerState::input, "The input it writes, 'joint.hinge.force', ...")
      .def_readonly("sampled_at", &rodforge::ControllerState::sampled_at,
                    "Time of the last sample [s]; NaN before the first.")
      .def_readonly("target", &rodforge::ControllerState::target, "Target at the last sample.")
      .def_readonly("measurement", &rodforge::ControllerState::measurement,
                    "The measurement as the sensor gave it (delayed, quantised).")
      .def_readonly("error", &rodforge::ControllerState::error, "target - measurement.")
      .def_readonly("command", &rodforge::ControllerState::command, "The command held on its input.")
      .def_readonly("saturated", &rodforge::ControllerState::saturated, "Whether the command is at a limit.")
      .def("__repr__", [](const rodforge::ControllerState& c) {
        return "Controller('" + c.name + "', " + c.input + ", command=" + std::to_string(c.command) + ")";
      });

  py::class_<rodforge::NodeState>(m, "Node", "A node of the compiled model.")
      .def_readonly("name", &rodforge::NodeState::name)
      .def_property_readonly(
          "position", [](const rodforge::NodeState& n) { return vector_array(n.frame.position.data(), 3); },
          "Position in world [m].")
      .def_property_readonly(
          "rotation", [](const rodforge::NodeState& n) { return matrix_array(n.frame.rotation.data(), 3, 3); },
          "Rotation R_WN, shape (3, 3).")
      .def_property_readonly(
          "twist", [](const rodforge::NodeState& n) { return vector_array(n.twist.data(), 6); },
          "Body twist [v; w], components in the node frame (as tables/nodes.csv).")
      .def_readonly("frame", &rodforge::NodeState::frame, "The node's Frame, velocities in world.");

  py::class_<NamedView>(m, "NamedView", "Read-only mapping from names to items, computed when asked for.")
      .def("__getitem__", &NamedView::get)
      .def("__len__", [](const NamedView& v) { return v.names().size(); })
      .def("__contains__",
           [](const NamedView& v, const std::string& name) {
             const auto n = v.names();
             return std::find(n.begin(), n.end(), name) != n.end();
           })
      .def("__iter__", [](const NamedView& v) { return py::iter(py::cast(v.names())); })
      .def("keys", &NamedView::names)
      .def("items", [](const NamedView& v) {
        py::list out;
        for (const std::string& n : v.names()) out.append(py::make_tuple(n, v.get(n)));
        return out;
      });

  py::class_<NodesView>(m, "NodesView", "The model's nodes by index.")
      .def("__getitem__",
           [](const NodesView& v, int i) {
             if (i < 0) i += v.sim->node_count();
             if (i < 0 || i >= v.sim->node_count()) throw py::index_error("node index out of range");
             return v.sim->node(i);
           })
      .def("__len__", [](const NodesView& v) { return v.sim->node_count(); });

  py::class_<rodforge::Modes>(m, "Modes",
                              "The modes of a modal analysis file (tables/modes.csv, mode_shapes.csv), by increasing "
                              "eigenvalue; the arrays are read-only views of this object.")
      .def_readonly("about", &rodforge::Modes::about, "'reference' or 'static'.")
      .def_readonly("kinds", &rodforge::Modes::kinds, "Per mode: 'regular', 'rigid' or 'unstable'.")
      .def_readonly("node_names", &rodforge::Modes::node_names, "The compiled model's nodes.")
      .def_property_readonly("frequencies", &modes_vector<&rodforge::Modes::frequencies>,
                             "Undamped natural frequencies [Hz], shape (n_modes,).")
      .def_property_readonly("damping_ratios", &modes_vector<&rodforge::Modes::damping_ratios>,
                             "Damping ratios with joint dampers (else 0), shape (n_modes,).")
      .def_property_readonly("damped_frequencies", &modes_vector<&rodforge::Modes::damped_frequencies>,
                             "Damped frequencies [Hz] with joint dampers (else 0), shape (n_modes,).")
      .def_property_readonly(
          "shapes",
          [](py::object self) {
            const rodforge::Modes& r = self.cast<const rodforge::Modes&>();
            const auto modes = static_cast<py::ssize_t>(r.frequencies.size());
            return owned_view(r.shapes.data(), {modes, static_cast<py::ssize_t>(r.node_names.size()), 6}, self);
          },
          "Mode shapes (n_modes, n_nodes, 6): [ux, uy, uz, rx, ry, rz] per node in world, mass-normalised, as "
          "mode_shapes.csv.")
      .def("__len__", [](const rodforge::Modes& r) { return r.frequencies.size(); });

  py::class_<rodforge::LinearModel>(
      m, "LinearModel",
      "The linear model of a linearize analysis file (linear/*.mtx, index.json): M z'' + Dmp z' + K z = Bu u, "
      "y = Cz z + Cv z' + D u; x' = A x + B u, y = C x + D u with x = [z; z']. Dense read-only arrays (views of this "
      "object).")
      .def_readonly("about", &rodforge::LinearModel::about, "'reference' or 'static'.")
      .def_property_readonly("A", &linear_matrix<&rodforge::LinearModel::A>,
                             "(2 n_dof, 2 n_dof); empty when first_order is False.")
      .def_property_readonly("B", &linear_matrix<&rodforge::LinearModel::B>,
                             "(2 n_dof, n_inputs); empty when first_order is False.")
      .def_property_readonly("C", &linear_matrix<&rodforge::LinearModel::C>, "(n_outputs, 2 n_dof) [Cz Cv].")
      .def_property_readonly("D", &linear_matrix<&rodforge::LinearModel::D>, "(n_outputs, n_inputs).")
      .def_property_readonly("M", &linear_matrix<&rodforge::LinearModel::M>, "Mass on z, (n_dof, n_dof).")
      .def_property_readonly("Dmp", &linear_matrix<&rodforge::LinearModel::Dmp>, "Damping on z, (n_dof, n_dof).")
      .def_property_readonly("K", &linear_matrix<&rodforge::LinearModel::K>, "Stiffness on z, (n_dof, n_dof).")
      .def_property_readonly("Bu", &linear_matrix<&rodforge::LinearModel::Bu>, "(n_dof, n_inputs).")
      .def_property_readonly("Cz", &linear_matrix<&rodforge::LinearModel::Cz>, "(n_outputs, n_dof).")
      .def_property_readonly("Cv", &linear_matrix<&rodforge::LinearModel::Cv>, "(n_outputs, n_dof).")
      .def_readonly("first_order", &rodforge::LinearModel::first_order)
      .def_readonly("first_order_note", &rodforge::LinearModel::first_order_note, "Why A and B are empty, or ''.")
      .def_readonly("state_names", &rodforge::LinearModel::state_names)
      .def_readonly("state_units", &rodforge::LinearModel::state_units)
      .def_readonly("input_names", &rodforge::LinearModel::input_names)
      .def_readonly("input_units", &rodforge::LinearModel::input_units)
      .def_readonly("output_names", &rodforge::LinearModel::output_names)
      .def_readonly("output_units", &rodforge::LinearModel::output_units);

  m.def(
      "modes",
      [](const std::string& file, const std::map<std::string, double>& set, bool allow_large) {
        return rodforge::modes(file, set, library_options(allow_large));
      },
      py::arg("file"), py::arg("set") = std::map<std::string, double>{}, py::arg("allow_large") = false,
      "Solves the modes of a modal analysis file (`analysis: {type: modal}`) as `rodforge solve` does, about the "
      "reference state or the static equilibrium (about: static). Raises rodforge.Error.");
  m.def(
      "linearize",
      [](const std::string& file, const std::map<std::string, double>& set, bool allow_large) {
        return rodforge::linearize(file, set, library_options(allow_large));
      },
      py::arg("file"), py::arg("set") = std::map<std::string, double>{}, py::arg("allow_large") = false,
      "The linear state-space model of a linearize analysis file (`analysis: {type: linearize}`) as `rodforge "
      "solve` writes it to linear/. Raises rodforge.Error.");
  m.def(
      "modes",
      [](py::object model, const std::map<std::string, double>& set, bool allow_large, const std::string& base_dir) {
        const rodforge::Document doc = to_document(model, "");
        return rodforge::modes(doc, set, library_options(allow_large), base_dir);
      },
      py::kw_only(), py::arg("model"), py::arg("set") = std::map<std::string, double>{}, py::arg("allow_large") = false,
      py::arg("base_dir") = "",
      "The modes of a modal analysis built in code: `model` is its tree as Simulation(model=...) takes it. Raises "
      "rodforge.Error naming key paths, TypeError naming the path of a value of another Python type.");
  m.def(
      "linearize",
      [](py::object model, const std::map<std::string, double>& set, bool allow_large, const std::string& base_dir) {
        const rodforge::Document doc = to_document(model, "");
        return rodforge::linearize(doc, set, library_options(allow_large), base_dir);
      },
      py::kw_only(), py::arg("model"), py::arg("set") = std::map<std::string, double>{}, py::arg("allow_large") = false,
      py::arg("base_dir") = "",
      "The linear model of a linearize analysis built in code (`model` as Simulation(model=...) takes it). Raises "
      "rodforge.Error naming key paths.");

  py::class_<Simulation>(m, "Simulation",
                         "A model or project file (or its tree built in code: model={...}) built as `rodforge run FILE "
                         "--set NAME=VALUE` builds it, at t = 0.\n"
                         "Stepping needs `analysis: {type: dynamic}`; its steps are `rodforge solve`'s.")
      .def(py::init([](const std::string& file, const std::map<std::string, double>& set, bool allow_large) {
             return std::make_unique<Simulation>(file, set, library_options(allow_large));
           }),
           py::arg("file"), py::arg("set") = std::map<std::string, double>{}, py::arg("allow_large") = false,
           "Reads, resolves and compiles FILE (a model or project file) with `set` values (model paths such as "
           "'joints.j1.stiffness', or project parameters). Raises rodforge.Error with the CLI's file:line:col "
           "messages.")
      .def(py::init([](py::object model, const std::map<std::string, double>& set, bool allow_large,
                       const std::string& base_dir) {
             const rodforge::Document doc = to_document(model, "");
             return std::make_unique<Simulation>(doc, set, library_options(allow_large), base_dir);
           }),
           py::kw_only(), py::arg("model"), py::arg("set") = std::map<std::string, double>{},
           py::arg("allow_large") = false, py::arg("base_dir") = "",
           "A model (or project) file built in code: `model` is its tree as YAML reads it (dicts, lists, str, int, "
           "float, bool, None; NumPy arrays as lists), read and checked as a file of that content is. Relative file "
           "references (tables, meshes, gain matrices) start from base_dir ('': the current folder). Raises "
           "rodforge.Error whose messages name key paths ('model (built in code): beams[0].section.EA: error: "
           "...'), and TypeError naming the path of a value of another Python type.")
      .def_property_readonly("t", &Simulation::time, "Time [s].")
      .def_property_readonly("time", &Simulation::time, "Time [s].")
      .def_property_readonly("duration", &Simulation::duration, "The model's analysis duration [s].")
      .def_property_readonly("steps", &Simulation::steps, "Accepted steps so far.")
      .def_property_readonly("analysis", &Simulation::analysis, "'static', 'dynamic' or 'modal'.")
      .def_property_readonly("file", &Simulation::file, "The file given; '' for a model built in code.")
      .def_property_readonly("warnings", &Simulation::warnings, "The model's warnings, as the CLI prints them.")
      .def("step", &Simulation::step,
           "One accepted time step; False (nothing done) at the duration. Raises rodforge.Error when it fails.")
      .def("run_until", &Simulation::run_until, py::arg("t"), py::arg("callback") = nullptr,
           "Steps until t (or the duration), calling callback(sim) after every step (a controller: it may call "
           "set_input). Returns the number of steps. An exception from the callback propagates.")
      .def("run", &Simulation::run, py::arg("folder"), py::arg("callback") = nullptr, py::arg("realtime") = 0.0,
           "Solves from t = 0 into `folder` as `rodforge run FILE --set ... -o folder` does (folder/model/model.yaml, "
           "which `rodforge solve` runs as this did, tables, VTK files, summary.json ...), with the inputs set so far "
           "and callback(sim) at t = 0 and after every step. The "
           "stepped state is left as it was. realtime > 0 paces a dynamic run to the wall clock at that speed "
           "(1: real time), as `rodforge run --realtime`; summary.json's 'realtime' says how late the steps were.")
      .def("set_input", &Simulation::set_input, py::arg("name"), py::arg("value"),
           "Sets an input from the next step on: 'joint.NAME.force', 'joint.NAME.target', 'load.N', "
           "'actuation.BEAM' (input_names lists them). A NaN or infinite value raises rodforge.Error naming the "
           "input and the time (clear_input gives the profile back).")
      .def("clear_input", &Simulation::clear_input, py::arg("name"),
           "The model's profile for the input again, from the next step on.")
      .def("input", &Simulation::input, py::arg("name"), "The value set for an input, NaN when none.")
      .def_property_readonly("input_names", &Simulation::input_names, "Every input this model takes.")
      .def_property_readonly(
          "points",
          [](Simulation& s) {
            return NamedView{&s, ViewKind::Points};
          },
          py::keep_alive<0, 1>(), "Named points: sim.points['arm.end'].position.")
      .def_property_readonly(
          "bodies",
          [](Simulation& s) {
            return NamedView{&s, ViewKind::Bodies};
          },
          py::keep_alive<0, 1>(), "Rigid bodies, at their centres of gravity.")
      .def_property_readonly(
          "joints",
          [](Simulation& s) {
            return NamedView{&s, ViewKind::Joints};
          },
          py::keep_alive<0, 1>(), "Joints: sim.joints['j1'].q.")
      .def_property_readonly(
          "controllers",
          [](Simulation& s) {
            return NamedView{&s, ViewKind::Controllers};
          },
          py::keep_alive<0, 1>(), "The model file's controllers: sim.controllers['hold_angle'].command.")
      .def_property_readonly(
          "nodes", [](Simulation& s) { return NodesView{&s}; }, py::keep_alive<0, 1>(), "Nodes by index.")
      .def_property_readonly(
          "node_positions",
          [](py::object self) {
            const Simulation::PositionsView v = self.cast<const Simulation&>().node_positions_view();
            const auto d = static_cast<py::ssize_t>(sizeof(double));
            py::array_t<double> a({static_cast<py::ssize_t>(v.count), py::ssize_t{3}}, {v.stride * d, d}, v.data, self);
            a.attr("setflags")(py::arg("write") = false);
            return a;
          },
          "Every node's world position [m], shape (n_nodes, 3): a read-only view of the simulation's state (no "
          "copy; its base is the Simulation), updated in place by each step.")
      .def_property_readonly("beams", &Simulation::beam_names, "Beam names.")
      .def(
          "sections",
          [](const Simulation& s, const std::string& beam) {
            const std::vector<rodforge::SectionState> secs = s.sections(beam);
            const py::ssize_t n = static_cast<py::ssize_t>(secs.size());
            py::array_t<double> arc(n), strain({n, py::ssize_t{6}}), stress({n, py::ssize_t{6}});
            auto a = arc.mutable_unchecked<1>();
            auto e = strain.mutable_unchecked<2>();
            auto f = stress.mutable_unchecked<2>();
            for (py::ssize_t i = 0; i < n; ++i) {
              a(i) = secs[i].s;
              for (int k = 0; k < 6; ++k) e(i, k) = secs[i].strain[k], f(i, k) = secs[i].stress[k];
            }
            py::dict out;
            out["s"] = arc;
            out["strain"] = strain;
            out["stress"] = stress;
            return out;
          },
          py::arg("beam"),
          "Per element of the beam: 's' (arc length of its middle), 'strain' and 'stress' (n, 6) in the section "
          "frame, as tables/elements.csv.");
}
