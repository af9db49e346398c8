// `wrench_balancing model`: evaluates the wrench model, eq. (1)-(9), for one configuration and
// prints every quantity as one JSON object (tray frame, SI units).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <wrench_balancing/model/wrench_model.hpp>

#include "command_registry.hpp"
#include "json_util.hpp"

namespace wrench_balancing::cli {
namespace {

struct ModelArguments {
  std::vector<double> p1, p2, com, f_com;
  double min_grasp_distance = model::WrenchModelOptions{}.min_grasp_distance;
  double force_tolerance = model::BalanceTolerance{}.force;
  double torque_tolerance = model::BalanceTolerance{}.torque;
};

void run_model(const ModelArguments& args) {
  const Vector3 p1 = to_vector3(args.p1, "--p1");
  const Vector3 p2 = to_vector3(args.p2, "--p2");
  const Vector3 p_com = to_vector3(args.com, "--com");
  const Vector3 f_com = to_vector3(args.f_com, "--f-com");
  model::WrenchModelOptions options;
  options.min_grasp_distance = args.min_grasp_distance;
  const model::WrenchModelResult result = model::evaluate(p1, p2, p_com, f_com, options);
  if (result.status == Status::kDegenerate) {
    throw UsageError("--p1 and --p2 are " + format_number((p2 - p1).norm()) +
                     " m apart, closer than --min-grasp-distance " +
                     format_number(args.min_grasp_distance) +
                     " m: the grasp line p_r = p2 - p1 is undefined (eq. 3 divides by |p_r|^2)");
  }
  if (!result.ok()) {
    throw UsageError("the wrench model rejected the input: " +
                     std::string(to_string(result.status)));
  }
  const model::WrenchModelQuantities& q = result.quantities;
  const model::BalanceTolerance tolerance{args.force_tolerance, args.torque_tolerance};
  Json out;
  out["r1"] = to_json_array(q.r1);
  out["r2"] = to_json_array(q.r2);
  out["p_r"] = to_json_array(q.p_r);
  out["r1_prime"] = q.r1_prime;
  out["r2_prime"] = q.r2_prime;
  out["f1"] = to_json_array(q.f1);
  out["f2"] = to_json_array(q.f2);
  out["tau1"] = to_json_array(q.tau1);
  out["tau2"] = to_json_array(q.tau2);
  out["r_a"] = to_json_array(q.r_a);
  out["f_e"] = to_json_array(q.f_e);
  out["tau_e"] = to_json_array(q.tau_e);
  out["balanced"] = model::is_balanced(q, tolerance);
  print_json(std::cout, out);
}

void setup_model(CLI::App& app) {
  auto args = std::make_shared<ModelArguments>();
  add_vector3_option(app, "--p1", args->p1, "grasp point 1 in the tray frame [m]")->required();
  add_vector3_option(app, "--p2", args->p2, "grasp point 2 in the tray frame [m]")->required();
  add_vector3_option(app, "--com", args->com, "load COM projected on the tray surface [m]")
      ->required();
  add_vector3_option(app, "--f-com", args->f_com,
                     "force the load exerts at the COM, tray frame [N] (e.g. 0 0 -9.81 for 1 kg)")
      ->required();
  app.add_option("--min-grasp-distance", args->min_grasp_distance,
                 "grasps closer than this are degenerate [m]")
      ->capture_default_str();
  app.add_option("--force-tolerance", args->force_tolerance,
                 "|f_e| below this counts as balanced (Definition 1) [N]")
      ->capture_default_str();
  app.add_option("--torque-tolerance", args->torque_tolerance,
                 "|tau_e| below this counts as balanced (Definition 1) [N m]")
      ->capture_default_str();
  app.callback([args] { run_model(*args); });
}

const bool kModelRegistered = register_command(
    {"model", "Evaluate the wrench model, eq. (1)-(9), for one grasp configuration (JSON out)",
     setup_model});

}  // namespace
}  // namespace wrench_balancing::cli
