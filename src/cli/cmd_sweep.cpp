// `wrench_balancing sweep`: seeded random episodes on the mock (sim/sweep.hpp): 1-4 boxes anywhere
// on the tray, random initial grasps, random reachable tray poses. Prints the counts of
// collisions, payload violations and every request's outcome with its reason.

#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include <wrench_balancing/sim/sweep.hpp>

#include "command_registry.hpp"
#include "json_util.hpp"

namespace wrench_balancing::cli {
namespace {

struct SweepArguments {
  int episodes = 200;
  std::uint32_t first_seed = 1;
  bool json = false;
};

void run_sweep_command(const SweepArguments& args) {
  if (args.episodes < 1) {
    throw UsageError("--episodes = " + std::to_string(args.episodes) + ": must be at least 1");
  }
  const sim::SweepSummary sum = sim::run_sweep(args.first_seed, args.episodes);
  if (args.json) {
    Json out;
    out["episodes"] = sum.episodes;
    out["first_seed"] = args.first_seed;
    out["requests"] = sum.requests;
    out["collisions"] = sum.collisions;
    out["episodes_with_collisions"] = sum.episodes_with_collisions;
    out["payload_violations"] = sum.payload_violations;
    out["dropped"] = sum.dropped;
    Json outcomes = Json::object();
    for (const auto& [what, n] : sum.outcomes) outcomes[what] = n;
    out["outcomes"] = outcomes;
    Json notable = Json::array();
    for (const sim::SweepEpisode& e : sum.episodes_run) {
      if (e.collisions == 0 && !e.payload_violation && !e.dropped) continue;
      Json j;
      j["seed"] = e.seed;
      j["collisions"] = e.collisions;
      if (e.collisions > 0) j["last_collision"] = e.last_collision;
      j["payload_violation"] = e.payload_violation;
      j["dropped"] = e.dropped;
      if (e.dropped) j["failure"] = e.failure;
      // What to draw it from: the objects and, per request and arm, the executed contacts.
      Json objects = Json::array();
      for (const model::PlacedObject& o : e.final_objects) {
        Json footprint = Json::array();
        for (const Vector2& v : o.footprint.vertices()) footprint.push_back({v.x(), v.y()});
        objects.push_back({{"name", o.name}, {"footprint", footprint}});
      }
      j["objects"] = objects;
      Json requests = Json::array();
      for (std::size_t r = 0; r < e.executed.size(); ++r) {
        Json paths = Json::array();
        for (const planning::ContactPath& path : e.executed[r]) {
          Json contacts = Json::array();
          for (const planning::ContactWaypoint& c : path) {
            contacts.push_back({c.p_T.x(), c.p_T.y(), c.theta});
          }
          paths.push_back(contacts);
        }
        requests.push_back({{"outcome", e.request_outcomes[r]}, {"paths", paths}});
      }
      j["requests"] = requests;
      notable.push_back(j);
    }
    out["episodes_to_look_at"] = notable;
    // Every request that did not balance, with the planner's message (its reason in full).
    Json refused = Json::array();
    for (const sim::SweepEpisode& e : sum.episodes_run) {
      for (std::size_t r = 0; r < e.request_outcomes.size(); ++r) {
        if (e.request_outcomes[r].rfind("balanced:", 0) == 0) continue;
        refused.push_back({{"seed", e.seed},
                           {"outcome", e.request_outcomes[r]},
                           {"planner", e.request_messages[r]}});
      }
    }
    out["not_balanced"] = refused;
    print_json(std::cout, out);
    return;
  }
  std::cout << "wrench_balancing sweep: " << sum.episodes << " seeded random episodes (seeds "
            << args.first_seed << " to "
            << args.first_seed + static_cast<std::uint32_t>(sum.episodes) - 1 << ") on the mock\n\n"
            << "  requests                 " << sum.requests << "\n"
            << "  collisions               " << sum.collisions << " (in "
            << sum.episodes_with_collisions << " episodes)\n"
            << "  payload violations       " << sum.payload_violations << " episodes\n"
            << "  dropped                  " << sum.dropped << " episodes\n\n"
            << "  request outcomes:\n";
  for (const auto& [what, n] : sum.outcomes) {
    std::cout << "    " << std::setw(5) << n << "  " << what << "\n";
  }
  for (const sim::SweepEpisode& e : sum.episodes_run) {
    if (e.collisions > 0) std::cout << "  seed " << e.seed << ": " << e.last_collision << "\n";
    if (e.dropped) std::cout << "  seed " << e.seed << ": dropped: " << e.failure << "\n";
  }
}

void setup_sweep(CLI::App& app) {
  auto args = std::make_shared<SweepArguments>();
  app.add_option("--episodes", args->episodes, "how many episodes")->capture_default_str();
  app.add_option("--first-seed", args->first_seed, "seed of the first episode (then +1 each)")
      ->capture_default_str();
  app.add_flag("--json", args->json, "print the counts as JSON");
  app.callback([args] { run_sweep_command(*args); });
}

const bool kSweepRegistered = register_command(
    {"sweep",
     "Seeded random episodes on the mock (1-4 objects anywhere, random grasps and tray poses): "
     "counts of collisions, payload violations and request outcomes",
     setup_sweep});

}  // namespace
}  // namespace wrench_balancing::cli
