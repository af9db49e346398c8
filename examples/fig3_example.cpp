// Draws a picture like the paper's Fig. 3: for two COM positions on the paper's tray, the grasp
// points that balance only the forces (beta = 0), only the torques (alpha = 0), or both, inside
// the two rectangular grasp regions. Panel (b) adds the distance cost's effect: without it
// (gamma = 0) "both" may end with the grasps too close; with gamma = 1000, d_min = 0.15 m they
// are pushed apart. Writes fig3.svg into the current directory (docs/images/fig3.svg is a copy).

#include <cstdio>
#include <string>

#include <wrench_balancing/io/svg.hpp>
#include <wrench_balancing/optimization/balancing_solver.hpp>

using namespace wrench_balancing;
using namespace wrench_balancing::optimization;

namespace {

io::SvgStyle style(const std::string& stroke, const std::string& fill, double width,
                   double opacity = 1.0, const std::string& dash = "") {
  io::SvgStyle s;
  s.stroke = stroke;
  s.fill = fill;
  s.stroke_width = width;
  s.opacity = opacity;
  s.dash = dash;
  return s;
}

struct Drawn {
  const char* label;
  const char* colour;
  BalancingResult result;
};

BalancingResult solve(const BalancingProblem& base, double alpha, double beta, double gamma,
                      const GraspPair& start) {
  BalancingProblem p = base;
  p.weights.alpha = alpha;
  p.weights.beta = beta;
  p.weights.gamma = gamma;
  MultiStartOptions ms;
  ms.initial = start;
  if (gamma == 0.0) {  // show the local answer from a close start: nothing pushes it away
    return solve_local(p, start);
  }
  return solve_global(p, ms);
}

void draw_panel(io::SvgDocument& svg, const Vector2& offset, const BalancingProblem& problem,
                const model::TrayModel& tray, const std::vector<Drawn>& drawn,
                const std::string& title) {
  auto shifted = [&](const std::vector<Vector2>& pts) {
    std::vector<Vector2> out;
    for (const auto& p : pts) out.push_back(p + offset);
    return out;
  };
  svg.polygon(shifted(tray.outline.vertices()), style("#444444", "#f4f1ea", 1.5));
  for (const GraspRegion* region : {&problem.region1, &problem.region2}) {
    for (const auto& piece : region->pieces()) {
      svg.polygon(shifted(piece.polygon.vertices()), style("#999999", "#dddddd", 1.0, 0.8, "4 2"));
    }
  }
  for (const Drawn& d : drawn) {
    const Vector2 a = d.result.p1 + offset, b = d.result.p2 + offset;
    svg.line(a, b, style(d.colour, "none", 1.5, 1.0, "5 3"));
    svg.circle_px(a, 5.0, style(d.colour, d.colour, 1.0));
    svg.circle_px(b, 5.0, style(d.colour, d.colour, 1.0));
  }
  const Vector2 c = problem.p_com.head<2>() + offset;
  svg.circle_px(c, 6.0, style("#000000", "#ffffff", 2.0));
  svg.circle_px(c, 2.0, style("#000000", "#000000", 1.0));
  svg.text(c + Vector2(0.008, 0.008), "p_com", 12.0);
  svg.text(Vector2(offset.x(), 0.125), title, 14.0, "middle");
}

}  // namespace

int main() {
  const model::TrayModel tray = model::TrayModel::paper_tray();
  BalancingProblem problem;
  problem.f_com = Vector3(0.0, 0.0, -0.5 * kStandardGravity);
  problem.weights.d_min = 0.15;
  const GraspRegions regions = rectangle_regions(tray);
  problem.region1 = regions.region1;
  problem.region2 = regions.region2;
  const GraspPair far_start{Vector2(-0.12, 0.0), Vector2(0.12, 0.0)};

  // (a) COM off-centre: the three weightings give three different answers.
  BalancingProblem a = problem;
  a.p_com = Vector3(0.045, 0.035, 0.0);
  const std::vector<Drawn> panel_a{
      {"forces only (beta = 0)", "#1f77b4", solve(a, 10.0, 0.0, 1000.0, far_start)},
      {"torques only (alpha = 0)", "#d62728", solve(a, 0.0, 100.0, 1000.0, far_start)},
      {"both (alpha = 10, beta = 100)", "#2ca02c", solve(a, 10.0, 100.0, 1000.0, far_start)}};

  // (b) COM near the tray's long edge, between the regions: balancing both without the distance
  // cost lets the grasps end close together; gamma = 1000, d_min = 0.15 m separates them.
  BalancingProblem b = problem;
  b.p_com = Vector3(0.0, 0.085, 0.0);
  const GraspPair close_start{Vector2(-0.055, 0.08), Vector2(0.055, 0.09)};
  const std::vector<Drawn> panel_b{
      {"forces only (beta = 0)", "#1f77b4", solve(b, 10.0, 0.0, 1000.0, far_start)},
      {"torques only (alpha = 0)", "#d62728", solve(b, 0.0, 100.0, 1000.0, far_start)},
      {"both, gamma = 0 (too close)", "#98df8a", solve(b, 10.0, 100.0, 0.0, close_start)},
      {"both, gamma = 1000, d_min = 0.15", "#2ca02c", solve(b, 10.0, 100.0, 1000.0, close_start)}};

  io::SvgDocument svg(960, 420, Vector2(-0.17, -0.2), Vector2(0.57, 0.14), 20.0);
  draw_panel(svg, Vector2(0.0, 0.0), a, tray, panel_a, "(a)");
  draw_panel(svg, Vector2(0.40, 0.0), b, tray, panel_b, "(b)");
  // Legend below the panels.
  const std::vector<Drawn>* panels[] = {&panel_a, &panel_b};
  for (int k = 0; k < 2; ++k) {
    double y = -0.125;
    for (const Drawn& d : *panels[k]) {
      const Vector2 at(-0.15 + 0.40 * k, y);
      svg.circle_px(at, 5.0, style(d.colour, d.colour, 1.0));
      svg.text(at + Vector2(0.012, -0.004), d.label, 12.0);
      y -= 0.02;
    }
  }
  svg.save("fig3.svg");

  std::printf("Fig. 3-style balancing solutions on the 300 x 200 mm tray (tray frame, metres)\n");
  const char* names[] = {"(a)", "(b)"};
  for (int k = 0; k < 2; ++k) {
    for (const Drawn& d : *panels[k]) {
      const auto& q = d.result.wrench.quantities;
      std::printf(
          "%s %-32s p1 = (%+.3f, %+.3f)  p2 = (%+.3f, %+.3f)  |p_r| = %.3f  |f_e| = %.3f N"
          "  |tau_e| = %.4f N m\n",
          names[k], d.label, d.result.p1.x(), d.result.p1.y(), d.result.p2.x(), d.result.p2.y(),
          (d.result.p2 - d.result.p1).norm(), q.f_e.norm(), q.tau_e.norm());
    }
  }
  std::printf("wrote fig3.svg\n");
  return 0;
}
