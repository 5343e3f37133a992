// samples/library/pendulum_controller.cpp — the library API from a program of its own: a proportional controller on
// the shoulder of samples/dynamics/flexible_pendulum_joint.yaml, through the joint torque, stepped to 2 s.
#include <cstdio>
#include <exception>
#include <rodforge/simulation.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MODEL.yaml [OUT]\n", argv[0]);
    return 2;
  }
  try {
    rodforge::Simulation sim(argv[1]);
    const double target = -0.5, kp = 2.0;  // [rad], [N m/rad]
    const auto controller = [&](rodforge::Simulation& s) {
      const rodforge::JointState j = s.joint("shoulder");
      // Proportional only: fed back once per step, a derivative term would excite the rod's stiff first element.
      s.set_input("joint.shoulder.force", kp * (target - j.q));
    };
    if (argc > 2) {
      sim.run(argv[2], controller);  // the CLI's outputs, the controller in the loop
      std::printf("results in %s\n", argv[2]);
      return 0;
    }
    sim.run_until(sim.duration(), controller);
    const rodforge::Vec3 tip = sim.point("rod.end").position;
    std::printf("t = %.3f s: shoulder at %.4f rad, tip at (%.4f, %.4f, %.4f) m\n", sim.time(), sim.joint("shoulder").q,
                tip[0], tip[1], tip[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
