// How to call the wrench model (eq. 1-9) from your own code: a 300 x 200 mm tray held at the
// middle of its short edges, a 0.2 kg object placed off-centre. Prints each arm's load and the
// balance errors, then shows that moving the grasps to put the COM on the grasp line removes
// the torque error (Definition 1).

#include <cstdio>

#include <wrench_balancing/model/wrench_model.hpp>

int main() {
  using wrench_balancing::Status;
  using wrench_balancing::Vector3;
  namespace model = wrench_balancing::model;

  // Tray frame T: origin at the tray centre, z up along the surface normal.
  const Vector3 p1(-0.15, 0.0, 0.0);     // left grasp [m]
  const Vector3 p2(0.15, 0.0, 0.0);      // right grasp [m]
  const Vector3 p_com(0.05, 0.04, 0.0);  // load COM on the surface [m]
  const Vector3 f_com(0.0, 0.0, -0.2 * wrench_balancing::kStandardGravity);  // its weight [N]

  const model::WrenchModelResult before = model::evaluate(p1, p2, p_com, f_com);
  if (!before.ok()) {
    std::printf("model undefined: %s\n", wrench_balancing::to_string(before.status).data());
    return 1;
  }
  const model::WrenchModelQuantities& q = before.quantities;
  std::printf("arm 1 carries %.3f N, arm 2 carries %.3f N (f1 + f2 = %.3f N)\n", q.f1.norm(),
              q.f2.norm(), (q.f1 + q.f2).norm());
  std::printf("|f_e| = %.3f N, |tau_e| = %.4f N m, balanced: %s\n", q.f_e.norm(), q.tau_e.norm(),
              model::is_balanced(q) ? "yes" : "no");

  // Slide both grasps by the COM's y offset so that p_com lies on the grasp line (r_a = 0) and
  // midway between the grasps (r'_1 = r'_2): both errors vanish.
  const Vector3 shift(p_com.x(), p_com.y(), 0.0);
  const model::WrenchModelResult after = model::evaluate(p1 + shift, p2 + shift, p_com, f_com);
  std::printf("after sliding: |f_e| = %.2e N, |tau_e| = %.2e N m, balanced: %s\n",
              after.quantities.f_e.norm(), after.quantities.tau_e.norm(),
              model::is_balanced(after.quantities) ? "yes" : "no");
  return model::is_balanced(after.quantities) ? 0 : 1;
}
