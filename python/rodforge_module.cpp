// python/rodforge_module.cpp — the Python module `rodforge` (pybind11): rodforge::Simulation with NumPy arrays,
// name-keyed views of points, bodies and joints, and Python callbacks run each step (python/rodforge.pyi).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "rodforge/simulation.hpp"

namespace py = pybind11;
using rodforge::Simulation;

namespace {

py::array_t<double> vector_array(const double* data, py::ssize_t n) { return py::array_t<double>(n, data); }

py::array_t<double> matrix_array(const double* data, py::ssize_t rows, py::ssize_t cols) {
  return py::array_t<double>({rows, cols}, data);
}

// sim.points / sim.bodies / sim.joints: a read-only mapping by name, each item computed when it is asked for.
enum class ViewKind { Points, Bodies, Joints };

struct NamedView {
  Simulation* sim;
  ViewKind kind;
  std::vector<std::string> names() const {
    switch (kind) {
      case ViewKind::Points:
        return sim->point_names();
      case ViewKind::Bodies:
        return sim->body_names();
      case ViewKind::Joints:
        break;
    }
    return sim->joint_names();
  }
  py::object get(const std::string& name) const {
    try {
      if (kind == ViewKind::Joints) return py::cast(sim->joint(name));
      return py::cast(kind == ViewKind::Points ? sim->point(name) : sim->body(name));
    } catch (const rodforge::Error& e) {  // the library's message names the nearest; a mapping raises KeyError
      throw py::key_error(e.what());
    }
  }
};

struct NodesView {
  Simulation* sim;
};

}  // namespace

PYBIND11_MODULE(rodforge, m) {
  m.doc() =
      "rodforge: geometrically exact beam and multibody simulations of soft robots, stepped from Python.\n\n"
      "sim = rodforge.Simulation('model.yaml', set={'joints.j1.stiffness': 2.0})\n"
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

  py::class_<Simulation>(m, "Simulation",
                         "A model or project file built as `rodforge run FILE --set NAME=VALUE` builds it, at t = 0.\n"
                         "Stepping needs `analysis: {type: dynamic}`; its steps are `rodforge solve`'s.")
      .def(py::init([](const std::string& file, const std::map<std::string, double>& set, bool allow_large) {
             rodforge::Options o;
             o.allow_large = allow_large;
             return std::make_unique<Simulation>(file, set, o);
           }),
           py::arg("file"), py::arg("set") = std::map<std::string, double>{}, py::arg("allow_large") = false,
           "Reads, resolves and compiles FILE (a model or project file) with `set` values (model paths such as "
           "'joints.j1.stiffness', or project parameters). Raises rodforge.Error with the CLI's file:line:col "
           "messages.")
      .def_property_readonly("t", &Simulation::time, "Time [s].")
      .def_property_readonly("time", &Simulation::time, "Time [s].")
      .def_property_readonly("duration", &Simulation::duration, "The model's analysis duration [s].")
      .def_property_readonly("steps", &Simulation::steps, "Accepted steps so far.")
      .def_property_readonly("analysis", &Simulation::analysis, "'static', 'dynamic' or 'modal'.")
      .def_property_readonly("file", &Simulation::file)
      .def_property_readonly("warnings", &Simulation::warnings, "The model's warnings, as the CLI prints them.")
      .def("step", &Simulation::step,
           "One accepted time step; False (nothing done) at the duration. Raises rodforge.Error when it fails.")
      .def("run_until", &Simulation::run_until, py::arg("t"), py::arg("callback") = nullptr,
           "Steps until t (or the duration), calling callback(sim) after every step (a controller: it may call "
           "set_input). Returns the number of steps. An exception from the callback propagates.")
      .def("run", &Simulation::run, py::arg("folder"), py::arg("callback") = nullptr,
           "Solves from t = 0 into `folder` as `rodforge run FILE --set ... -o folder` does (tables, VTK files, "
           "summary.json ...), with the inputs set so far and callback(sim) at t = 0 and after every step. The "
           "stepped state is left as it was.")
      .def("set_input", &Simulation::set_input, py::arg("name"), py::arg("value"),
           "Sets an input from the next step on: 'joint.NAME.force', 'joint.NAME.target', 'load.N', "
           "'actuation.BEAM' (input_names lists them); NaN gives the model's profile back.")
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
          "nodes", [](Simulation& s) { return NodesView{&s}; }, py::keep_alive<0, 1>(), "Nodes by index.")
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
