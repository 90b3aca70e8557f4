// How planning time grows with the problem. Two families of scenarios, composed here in code:
//   blocks_n<N>  the paper's scenario 1 (examples/blocks.cpp) with N blue blocks, each with red
//                ones around it; every blue block goes from table A to table B. N = 2 is the
//                paper's scenario exactly; the tables grow in length for more blocks.
//   gates_k<K>   a row of K walls, each with a doorway closed by an enabled force field that a
//                button on its near side switches off; a block on a table behind the last wall
//                must be brought to a table in the first room.
// Each instance is planned with seeds 1..T (star routes, the default search), every solved plan
// re-checked by the independent validator (an invalid plan aborts with exit 1: a wrong plan is a
// defect, not a data point).
//   bench_growth [--trials T] [--time-limit S] [--families blocks,gates] [--sizes a,b,..]
//                [--svg FILE] [--write-scenarios DIR]
// Figures: growth_<instance>_{success,median_s,median_s_all_seeds,plan_length,samples,route_calls,
// expansions,ms_per_expansion}: medians over the solved seeds; median_s_all_seeds counts an
// unsolved seed at the time limit (exact while fewer than half the seeds fail, else a lower
// bound; the table marks a bound with >=). Then per family (and `all`) a least-squares fit of
// median time against median plan length over the solved instances:
// growth_<family>_{seconds_per_action,intercept_s,loglog_slope,fit_points} (a log-log slope
// <= 1: time grows no faster than linearly in plan length), and against the size (N or K)
// growth_<family>_loglog_slope_size. Beside each instance's plan length, the fewest actions that
// can solve it (growth_<instance>_min_plan_length, derived in min_plan_length) and the ratio
// (..._length_over_min).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/scenario_file.hpp"
#include "instances.hpp"
#include "support/report.hpp"

namespace {

using namespace htamp;

// ---------------------------------------------------------------------------------------------
// Builders (the same shapes as examples/example.hpp's)

io::BoxSpec box(std::string name, Vector3 size, Pose2 pose) { return {std::move(name), size, pose}; }
io::ObjectSpec block(std::string name, std::string table, double u, double v, std::string color) {
  return {std::move(name), Vector3(0.05, 0.05, 0.12), std::move(table), Pose2{u, v, 0.0}, std::move(color)};
}

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

/// Scenario 1 with `n` blue blocks. The first two blue blocks and the six red ones are the
/// paper's (examples/blocks.cpp, table coordinates of a 1.2 m table centred at y = 0). Every
/// further blue block k = 3..n stands 0.35 m further along table A, at the same 0.15 m from its
/// near edge, with one red block behind it (k odd) or one on either side of it, 9 cm centre to
/// centre (k even). Both tables grow by 0.35 m per extra blue block at their +y end (the world
/// poses of the paper's blocks stay where they were), and the room keeps 1.9 m beyond them.
io::Scenario blocks_instance(int n) {
  constexpr double base_len = 1.2, pitch = 0.35;
  const int extra = std::max(0, n - 2);
  const double len = base_len + pitch * extra;
  const double shift = (len - base_len) / 2;  // the table's centre in the paper's table frame
  io::Scenario s;
  s.name = "blocks_n" + std::to_string(n);
  s.description = "bench_growth: the paper's scenario 1 (Fig. 7) with " + std::to_string(n) +
                  " blue blocks. Move every blue block from table A to the empty table B. blue_1 stands in a cross "
                  "of red blocks 8 cm apart; blue_2 has a red block behind it (the paper's layout); every further "
                  "blue block stands " + fmt("%.2f", pitch) + " m further along A with one red block behind it "
                  "(odd) or one on either side (even). The tables are " + fmt("%.2f", len) + " m long.";
  s.robot.hand = io::Side::left;
  s.robot.model = "drchubo";
  s.robot.start = Pose2{0.0, 0.0, 0.0};
  const double top = base_len / 2 + pitch * extra;  // world y of the tables' +y ends
  s.room = {Vector2(-3.0, -2.5), Vector2(3.0, std::max(2.5, top + 1.9))};
  s.tables = {box("A", Vector3(0.6, len, 0.85), Pose2{1.6, shift, 0.0}),
              box("B", Vector3(0.6, len, 0.85), Pose2{-1.6, shift, 0.0})};
  auto put = [&](std::string name, double u, double v, const char* color) {
    s.objects.push_back(block(std::move(name), "A", u, v - shift, color));
  };
  int reds = 0;
  auto red = [&](double u, double v) { put("red_" + std::to_string(++reds), u, v, "red"); };
  put("blue_1", -0.15, 0.2, "blue");
  red(-0.23, 0.2), red(-0.07, 0.2), red(-0.15, 0.28), red(-0.15, 0.12);
  if (n >= 2) {
    put("blue_2", -0.15, -0.25, "blue");
    red(-0.05, -0.25), red(0.1, -0.05);
  }
  for (int k = 3; k <= n; ++k) {
    const double v = base_len / 2 + pitch * (k - 3) + pitch / 2;
    put("blue_" + std::to_string(k), -0.15, v, "blue");
    if (k % 2) red(-0.05, v);
    else red(-0.15, v - 0.09), red(-0.15, v + 0.09);
  }
  for (int k = 1; k <= n; ++k) s.goal.objects["blue_" + std::to_string(k)] = "B";
  return s;
}

/// A row of k walls across the room (x grows away from the start), 2.4 m apart, each with a
/// 1.2 m doorway in its middle closed by an enabled force field. Room 0 (the robot's start, the
/// table `near`) and every room before a wall have a pedestal with a button on it (the puzzle's
/// shapes: press point 0.95 m high, 0.1 m in from the pedestal's centre); pressing button i
/// switches field i off (releasing it switches the field back on). The last room holds table
/// `far` with one green block, which must end on table `near`.
io::Scenario gates_instance(int k) {
  constexpr double pitch = 2.4, half = 1.2;
  auto wall_x = [&](int i) { return (i - 1) * pitch + half; };  // wall i = 1..k
  io::Scenario s;
  s.name = "gates_k" + std::to_string(k);
  s.description = "bench_growth: " + std::to_string(k) + " wall" + (k > 1 ? "s" : "") +
                  " in a row, 2.4 m apart, each with a 1.2 m doorway closed by an enabled force field; the button "
                  "on the near side of wall i switches field i off. Bring the green block from table far, behind "
                  "the last wall, to table near in the first room.";
  s.robot.model = "drchubo";
  s.robot.start = Pose2{0.0, 0.0, 0.0};
  const double far_x = wall_x(k) + 1.8;
  s.room = {Vector2(-half, -2.5), Vector2(wall_x(k) + 2.8, 2.5)};
  const Vector3 wall(0.1, 1.9, 2.0), doorway(0.1, 1.2, 2.0);
  for (int i = 1; i <= k; ++i) {
    const std::string id = std::to_string(i);
    const double x = wall_x(i), room_c = x - half;  // the room before wall i, and its centre
    s.obstacles.push_back(box("wall_" + id + "_north", wall, Pose2{x, 1.55, 0.0}));
    s.obstacles.push_back(box("wall_" + id + "_south", wall, Pose2{x, -1.55, 0.0}));
    s.obstacles.push_back(box("pedestal_" + id, Vector3(0.3, 0.3, 0.75), Pose2{room_c, -1.0, 0.0}));
    s.buttons.push_back({"button_" + id, Vector3(room_c, -0.9, 0.95), io::ButtonState::Inactive});
    s.force_fields.push_back({"field_" + id, doorway, Pose2{x, 0.0, 0.0}, true});
    s.wiring.push_back({"button_" + id, {{}, {"field_" + id}}, {{"field_" + id}, {}}});
  }
  s.tables = {box("near", Vector3(1.0, 0.6, 0.8), Pose2{0.0, 1.6, 0.0}),
              box("far", Vector3(0.6, 1.2, 0.8), Pose2{far_x, 0.0, 0.0})};
  s.objects = {block("green", "far", -0.15, 0.0, "green")};
  s.goal.objects = {{"green", "near"}};
  return s;
}

/// The fewest actions that can solve an instance, and why (printed under the table):
///   blocks_n<N>: 4N. Each blue block needs a Pick, a MoveHolding (A and B are 3.2 m apart) and
///     a Place; the robot walks to A first (it starts 1.3 m from A's edge) and back to A after
///     each blue block but the last (1 + (N - 1) Moves). blue_1's cross of red blocks keeps the
///     search's motions away, but a standing trajectory drawn round the blocks that stay gets
///     past it (action elimination finds one on some seeds: blocks_n2 plans of 8 actions that
///     the validator passes), so no red move is counted.
///   gates_k<K>: 2K + 4. Each field closes the only way on and only its button, on the near side,
///     opens it: (Move, PressDown) per gate, then Move to `far`, Pick, MoveHolding, Place.
int min_plan_length(const std::string& family, int n) { return family == "blocks" ? 4 * n : 2 * n + 4; }
const char* min_plan_length_rule(const std::string& family) {
  return family == "blocks"
             ? "blocks_n<N>: 4N = 1 Move to A, per blue block Pick + MoveHolding + Place, a Move back to A between "
               "blue blocks (N - 1); a motion drawn round blue_1's cross of red blocks gets past it, so no red move"
             : "gates_k<K>: 2K + 4 = (Move, PressDown) per gate, then Move, Pick, MoveHolding, Place";
}

// ---------------------------------------------------------------------------------------------
// Statistics

/// Least squares y = a x + b; false with fewer than two distinct x.
bool fit_line(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b) {
  const std::size_t n = x.size();
  if (n < 2) return false;
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < n; ++i) sx += x[i], sy += y[i];
  const double mx = sx / static_cast<double>(n), my = sy / static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  if (!(sxx > 1e-12)) return false;
  a = sxy / sxx;
  b = my - a * mx;
  return true;
}

struct Instance {
  std::string family, name;
  int size = 0;
  io::Scenario scenario;
  int trials = 0, solved = 0;
  std::vector<double> seconds, length, samples, route_calls, expansions, ms_per_expansion;
  std::vector<double> seconds_all;  // every seed, a timed-out one counted at the time limit
  std::vector<std::string> failures;  // reasons of the unsolved trials
  double median_s() const { return bench::median(seconds); }
  double median_length() const { return bench::median(length); }
};

struct Fit {
  bool ok = false, log_ok = false;
  double a = 0, b = 0, slope = 0;
  std::size_t points = 0;
};

Fit fit_family(const std::vector<Instance>& all, const std::string& family) {
  std::vector<double> x, y, lx, ly;
  for (const Instance& in : all) {
    if ((family != "all" && in.family != family) || in.solved == 0) continue;
    x.push_back(in.median_length());
    y.push_back(in.median_s());
    if (x.back() > 0 && y.back() > 0) lx.push_back(std::log(x.back())), ly.push_back(std::log(y.back()));
  }
  Fit f;
  f.points = x.size();
  f.ok = fit_line(x, y, f.a, f.b);
  double c = 0;
  f.log_ok = fit_line(lx, ly, f.slope, c);
  return f;
}

// ---------------------------------------------------------------------------------------------
// The plot: time against plan length, on linear axes (left) and log-log axes (right, where a
// power law is a straight line and the slope is the exponent), one marker series per family,
// whiskers from the fastest to the slowest solved seed, each family's least-squares fit dashed.

double nice_step(double range, int target) {
  const double raw = range / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

std::string num(double v) { return fmt("%.1f", v); }

/// One set of axes: the data ranges and the box they are drawn in.
struct Panel {
  double left = 0, top = 0, width = 0, height = 0;
  bool log = false;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // data range (for log axes: positive)
  double X(double v) const {
    return left + width * (log ? std::log(v / x0) / std::log(x1 / x0) : (v - x0) / (x1 - x0));
  }
  double Y(double v) const {
    return top + height * (1 - (log ? std::log(v / y0) / std::log(y1 / y0) : (v - y0) / (y1 - y0)));
  }
};

/// Tick values: a 1-2-2.5-5 step on linear axes; 1, 2, 5 per decade on log axes.
std::vector<double> ticks(double lo, double hi, bool log) {
  std::vector<double> t;
  if (!log) {
    const double step = nice_step(hi - lo, 6);
    for (double v = lo; v <= hi + 1e-9 * step; v += step) t.push_back(v);
    return t;
  }
  for (double d = std::pow(10.0, std::floor(std::log10(lo))); d <= hi; d *= 10)
    for (const double m : {1.0, 2.0, 5.0})
      if (m * d >= lo * (1 - 1e-9) && m * d <= hi * (1 + 1e-9)) t.push_back(m * d);
  return t;
}

void draw_axes(std::ostringstream& o, const Panel& p, const std::string& title) {
  for (const double v : ticks(p.x0, p.x1, p.log)) {
    const double x = p.X(v);
    o << "<line x1=\"" << num(x) << "\" y1=\"" << num(p.top) << "\" x2=\"" << num(x) << "\" y2=\"" << num(p.top + p.height)
      << "\" stroke=\"#eee\"/>\n<line x1=\"" << num(x) << "\" y1=\"" << num(p.top + p.height) << "\" x2=\"" << num(x)
      << "\" y2=\"" << num(p.top + p.height + 5) << "\" stroke=\"black\"/>\n<text x=\"" << num(x) << "\" y=\""
      << num(p.top + p.height + 18) << "\" text-anchor=\"middle\">" << fmt("%g", v) << "</text>\n";
  }
  for (const double v : ticks(p.y0, p.y1, p.log)) {
    const double y = p.Y(v);
    o << "<line x1=\"" << num(p.left) << "\" y1=\"" << num(y) << "\" x2=\"" << num(p.left + p.width) << "\" y2=\"" << num(y)
      << "\" stroke=\"#eee\"/>\n<line x1=\"" << num(p.left - 5) << "\" y1=\"" << num(y) << "\" x2=\"" << num(p.left)
      << "\" y2=\"" << num(y) << "\" stroke=\"black\"/>\n<text x=\"" << num(p.left - 8) << "\" y=\"" << num(y + 4)
      << "\" text-anchor=\"end\">" << fmt("%g", v) << "</text>\n";
  }
  o << "<rect x=\"" << num(p.left) << "\" y=\"" << num(p.top) << "\" width=\"" << num(p.width) << "\" height=\""
    << num(p.height) << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << num(p.left + p.width / 2) << "\" y=\"" << num(p.top - 8) << "\" text-anchor=\"middle\">" << title
    << "</text>\n";
  o << "<text x=\"" << num(p.left + p.width / 2) << "\" y=\"" << num(p.top + p.height + 38)
    << "\" text-anchor=\"middle\">plan length [actions]</text>\n";
  o << "<text transform=\"translate(" << num(p.left - 46) << ' ' << num(p.top + p.height / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">planning time [s]</text>\n";
}

void draw_marker(std::ostringstream& o, bool square, double x, double y, const char* color) {
  if (square)
    o << "<rect x=\"" << num(x - 4) << "\" y=\"" << num(y - 4) << "\" width=\"8\" height=\"8\" fill=\"" << color << "\"/>\n";
  else
    o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"4.5\" fill=\"" << color << "\"/>\n";
}

struct Box2 {
  double x0, y0, x1, y1;
  bool hits(const Box2& b) const { return x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1; }
};

std::string render_svg(const std::vector<Instance>& all, const std::vector<std::string>& families, int trials,
                       double time_limit) {
  // Each family its own colour and marker, whichever families are plotted: blocks blue circles,
  // gates orange squares.
  const char* colors[] = {"#1f5fbf", "#d9480f"};
  const auto style = [](const std::string& fam) { return fam == "gates" ? 1 : 0; };
  double lmin = 1e300, lmax = 0, tmin = 1e300, tmax = 0;
  for (const Instance& in : all) {
    for (const double l : in.length) lmin = std::min(lmin, l), lmax = std::max(lmax, l);
    for (const double t : in.seconds) tmin = std::min(tmin, t), tmax = std::max(tmax, t);
  }
  if (lmax <= 0) lmin = 1, lmax = 10, tmin = 0.1, tmax = 1;  // nothing solved: empty axes
  const double W = 840, pw = 330, ph = 330, top = 56;
  Panel lin{64, top, pw, ph, false, 0, 0, 0, 0}, lg{64 + pw + 100, top, pw, ph, true, 0, 0, 0, 0};
  {
    const double xs = nice_step(lmax * 1.08, 6), ys = nice_step(tmax * 1.08, 6);
    lin.x1 = std::ceil(lmax * 1.08 / xs) * xs;
    lin.y1 = std::ceil(tmax * 1.08 / ys) * ys;
    lg.x0 = std::pow(10.0, std::floor(std::log10(lmin * 0.9)));
    lg.x1 = std::pow(10.0, std::ceil(std::log10(lmax * 1.1)));
    lg.y0 = std::pow(10.0, std::floor(std::log10(tmin * 0.9)));
    lg.y1 = std::pow(10.0, std::ceil(std::log10(tmax * 1.1)));
  }
  std::vector<std::string> unsolved;
  for (const Instance& in : all)
    if (in.solved == 0) unsolved.push_back(in.name + " (0/" + std::to_string(in.trials) + ")");
  const double legend_top = top + ph + 62;
  const double H = legend_top + 18.0 * static_cast<double>(families.size() + 2) + 10;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << num(H) << "\" viewBox=\"0 0 " << W
    << ' ' << num(H) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << lin.left << "\" y=\"22\" font-size=\"14\">bench_growth: planning time against plan length, median of "
    << trials << " seed" << (trials > 1 ? "s" : "") << " (the solved ones), time limit " << fmt("%g", time_limit)
    << " s</text>\n";
  draw_axes(o, lin, "linear axes");
  draw_axes(o, lg, "log-log axes (slope = exponent)");
  // A slope-1 guide on the log-log axes, through the point of the shortest plan.
  {
    const Instance* first = nullptr;
    for (const Instance& in : all)
      if (in.solved && (!first || in.median_length() < first->median_length())) first = &in;
    if (first) {
      const double k = first->median_s() / first->median_length();  // t = k L
      const double xa = std::max(lg.x0, lg.y0 / k), xb = std::min(lg.x1, lg.y1 / k);
      if (xb > xa)
        o << "<line x1=\"" << num(lg.X(xa)) << "\" y1=\"" << num(lg.Y(k * xa)) << "\" x2=\"" << num(lg.X(xb)) << "\" y2=\""
          << num(lg.Y(k * xb)) << "\" stroke=\"#999\" stroke-dasharray=\"1 3\"/>\n";
    }
  }
  for (const Panel* p : {&lin, &lg}) {
    // Labels already placed, and the markers with the space around them where a label would
    // read as theirs (a label keeps clear of every marker but its own by that margin).
    std::vector<Box2> taken;
    std::vector<std::pair<const Instance*, Box2>> markers;
    for (const Instance& in : all)
      if (in.solved) {
        const double x = p->X(in.median_length()), y = p->Y(in.median_s());
        markers.push_back({&in, {x - 8, y - 20, x + 8, y + 20}});
      }
    for (const std::string& fam : families) {
      const char* c = colors[style(fam)];
      const Fit fit = fit_family(all, fam);
      double lo = 1e300, hi = -1e300;
      for (const Instance& in : all)
        if (in.family == fam && in.solved) lo = std::min(lo, in.median_length()), hi = std::max(hi, in.median_length());
      if (!p->log && fit.ok) {
        // Clip t = a L + b to the axes.
        double xa = lo, xb = hi;
        if (fit.a > 0) xa = std::max(xa, -fit.b / fit.a);
        if (xb > xa)
          o << "<line x1=\"" << num(p->X(xa)) << "\" y1=\"" << num(p->Y(fit.a * xa + fit.b)) << "\" x2=\"" << num(p->X(xb))
            << "\" y2=\"" << num(p->Y(fit.a * xb + fit.b)) << "\" stroke=\"" << c << "\" stroke-dasharray=\"5 4\"/>\n";
      }
      if (p->log && fit.log_ok) {
        // The log-log fit through the family's geometric mean point.
        double sx = 0, sy = 0;
        int n = 0;
        for (const Instance& in : all)
          if (in.family == fam && in.solved) sx += std::log(in.median_length()), sy += std::log(in.median_s()), ++n;
        const double mx = sx / n, my = sy / n;
        auto t = [&](double L) { return std::exp(my + fit.slope * (std::log(L) - mx)); };
        o << "<line x1=\"" << num(p->X(lo)) << "\" y1=\"" << num(p->Y(t(lo))) << "\" x2=\"" << num(p->X(hi)) << "\" y2=\""
          << num(p->Y(t(hi))) << "\" stroke=\"" << c << "\" stroke-dasharray=\"5 4\"/>\n";
      }
      for (const Instance& in : all) {
        if (in.family != fam || in.solved == 0) continue;
        const double x = p->X(in.median_length()), y = p->Y(in.median_s());
        const auto [mn, mx] = std::minmax_element(in.seconds.begin(), in.seconds.end());
        o << "<line x1=\"" << num(x) << "\" y1=\"" << num(p->Y(*mn)) << "\" x2=\"" << num(x) << "\" y2=\"" << num(p->Y(*mx))
          << "\" stroke=\"" << c << "\"/>\n";
        draw_marker(o, style(fam) % 2 == 1, x, y, c);
        // The label: the instance's size after the family name (n8, k2), and seeds solved if not
        // all; the first place around the marker that no other label or marker covers.
        std::string label = in.name.substr(in.name.rfind('_') + 1);
        if (in.solved < in.trials) label += " (" + std::to_string(in.solved) + "/" + std::to_string(in.trials) + ")";
        // Only places next to the marker: a label that fits none is left out (crowded points).
        const double w = 5.8 * static_cast<double>(label.size()), h = 11;
        const double offsets[][2] = {{7, -7}, {-w / 2, -8}, {-w / 2, 20}, {7, 15}, {-7 - w, -7}, {-7 - w, 15}};
        double bx = 0, by = 0;
        bool placed = false;
        for (const auto& off : offsets) {
          const Box2 b{x + off[0], y + off[1] - h, x + off[0] + w, y + off[1]};
          const bool inside = b.x0 >= p->left && b.x1 <= p->left + p->width && b.y0 >= p->top && b.y1 <= p->top + p->height;
          bool clear = inside;
          for (const Box2& t : taken) clear = clear && !b.hits(t);
          const Box2 own{x - 5, y - 5, x + 5, y + 5};
          clear = clear && !b.hits(own);
          for (const auto& [owner, m] : markers) clear = clear && (owner == &in || !b.hits(m));
          if (clear) {
            bx = b.x0, by = b.y1, placed = true;
            break;
          }
        }
        if (!placed) continue;
        taken.push_back({bx, by - h, bx + w, by});
        o << "<text x=\"" << num(bx) << "\" y=\"" << num(by - 1) << "\" font-size=\"11\" fill=\"" << c << "\">"
          << xml_escape(label) << "</text>\n";
      }
    }
  }
  // Legend, below the panels.
  double y = legend_top;
  for (const std::string& fam : families) {
    const Fit fit = fit_family(all, fam);
    draw_marker(o, style(fam) % 2 == 1, lin.left + 4, y - 4, colors[style(fam)]);
    std::string text = fam == "blocks" ? "blocks_n&lt;N&gt;: N blue blocks" : fam == "gates" ? "gates_k&lt;K&gt;: K gates" : fam;
    if (fit.ok) text += fmt(";  least squares %.3f s per action", fit.a);
    if (fit.log_ok) text += fmt(", log-log slope %.2f", fit.slope);
    o << "<text x=\"" << num(lin.left + 16) << "\" y=\"" << num(y) << "\">" << text << "</text>\n";
    y += 18;
  }
  o << "<line x1=\"" << num(lin.left - 2) << "\" y1=\"" << num(y - 4) << "\" x2=\"" << num(lin.left + 10) << "\" y2=\""
    << num(y - 4) << "\" stroke=\"black\" stroke-dasharray=\"5 4\"/>\n";
  o << "<text x=\"" << num(lin.left + 16) << "\" y=\"" << num(y) << "\">least squares (log-log: power law)</text>\n";
  o << "<line x1=\"" << num(lin.left + 262) << "\" y1=\"" << num(y - 11) << "\" x2=\"" << num(lin.left + 262) << "\" y2=\""
    << num(y + 2) << "\" stroke=\"black\"/>\n<text x=\"" << num(lin.left + 272) << "\" y=\"" << num(y)
    << "\">fastest to slowest solved seed</text>\n";
  o << "<line x1=\"" << num(lin.left + 466) << "\" y1=\"" << num(y - 4) << "\" x2=\"" << num(lin.left + 478) << "\" y2=\""
    << num(y - 4) << "\" stroke=\"#999\" stroke-dasharray=\"1 3\"/>\n<text x=\"" << num(lin.left + 484) << "\" y=\""
    << num(y) << "\">slope 1 (linear growth)</text>\n";
  y += 18;
  std::string foot = "(s/T): s of T seeds solved.";
  if (!unsolved.empty()) {
    foot += " Not solved by any seed:";
    for (const std::string& u : unsolved) foot += " " + u;
  }
  o << "<text x=\"" << num(lin.left - 2) << "\" y=\"" << num(y) << "\" font-size=\"11\">" << xml_escape(foot) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_growth [--trials T] [--time-limit S] [--families blocks,gates] [--sizes a,b,..]\n"
               "                    [--svg FILE] [--write-scenarios DIR] [--elimination-draws D]\n"
               "  --sizes replaces the default sizes (blocks 2,4,6,8; gates 1,2,3,4) of every family given, 1..12\n");
  return 2;
}

bool parse_int(const std::string& s, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0') return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // The bundled DRC-HUBO; plans re-checked as htamp-validate does (every pair through FCL).
  const drchubo::Robot hubo;
  const backends::FclBackend fcl_only({backends::FclPairPolicy::FclOnly});
  int trials = 5;
  double time_limit = 60.0;
  std::vector<std::string> families{"blocks", "gates"};
  std::vector<int> sizes;  // empty: each family's defaults
  std::string svg_path, scenario_dir;
  int elimination_draws = humanoid::PlannerOptions{}.elimination_draws;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();
    const std::string v = argv[++i];
    if (a == "--trials") {
      if (!parse_int(v, trials) || trials < 1) {
        std::fprintf(stderr, "bench_growth: --trials expects a whole number >= 1, got \"%s\"\n", v.c_str());
        return 2;
      }
    } else if (a == "--time-limit") {
      char* end = nullptr;
      time_limit = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(time_limit > 0) || !std::isfinite(time_limit)) {
        std::fprintf(stderr, "bench_growth: --time-limit expects seconds > 0, got \"%s\"\n", v.c_str());
        return 2;
      }
    } else if (a == "--families") {
      families = bench::split_list(v);
      for (const std::string& f : families)
        if (f != "blocks" && f != "gates") {
          std::fprintf(stderr, "bench_growth: unknown family \"%s\" (blocks, gates)\n", f.c_str());
          return 2;
        }
      if (families.empty()) return usage();
    } else if (a == "--sizes") {
      sizes.clear();
      for (const std::string& p : bench::split_list(v)) {
        int n = 0;
        if (!parse_int(p, n) || n < 1 || n > 12) {
          std::fprintf(stderr, "bench_growth: --sizes expects whole numbers 1..12, got \"%s\"\n", p.c_str());
          return 2;
        }
        sizes.push_back(n);
      }
      if (sizes.empty()) return usage();
    } else if (a == "--elimination-draws") {
      if (!parse_int(v, elimination_draws) || elimination_draws < -1 || elimination_draws > 1000) {
        std::fprintf(stderr, "bench_growth: --elimination-draws expects a whole number in -1..1000, got \"%s\"\n", v.c_str());
        return 2;
      }
    } else if (a == "--svg") {
      svg_path = v;
    } else if (a == "--write-scenarios") {
      scenario_dir = v;
    } else {
      return usage();
    }
  }

  std::ofstream svg_file;  // opened now: a bad path fails before the long run, not after it
  if (!svg_path.empty()) {
    svg_file.open(svg_path, std::ios::binary);
    if (!svg_file) {
      std::fprintf(stderr, "bench_growth: cannot write %s\n", svg_path.c_str());
      return 2;
    }
  }

  std::vector<Instance> instances;
  for (const std::string& fam : families) {
    const std::vector<int> list = !sizes.empty() ? sizes : fam == "blocks" ? std::vector<int>{2, 4, 6, 8}
                                                                            : std::vector<int>{1, 2, 3, 4};
    for (const int n : list) {
      Instance in;
      in.family = fam;
      in.size = n;
      in.scenario = fam == "blocks" ? blocks_instance(n) : gates_instance(n);
      in.name = in.scenario.name;
      in.scenario.source = in.name;
      try {
        io::validate_scenario(in.scenario);  // the composed start must follow the file rules
        // ... and its file must load back to the same scenario (what htamp-plan would read).
        const std::string text = io::write_scenario(in.scenario);
        if (io::write_scenario(io::parse_scenario(text, in.name)) != text)
          throw io::InputError(in.name, "(written file)", "does not load back to the same scenario");
      } catch (const io::InputError& e) {
        std::fprintf(stderr, "bench_growth: the composed %s breaks a scenario rule: %s\n", in.name.c_str(), e.what());
        return 2;
      }
      instances.push_back(std::move(in));
    }
  }
  if (!scenario_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(scenario_dir, ec);
    for (const Instance& in : instances) {
      const std::filesystem::path p = std::filesystem::path(scenario_dir) / (in.name + ".json");
      std::ofstream f(p, std::ios::binary);
      f << io::write_scenario(in.scenario);
      if (!f) {
        std::fprintf(stderr, "bench_growth: cannot write %s\n", p.string().c_str());
        return 2;
      }
      std::fprintf(stderr, "  wrote %s\n", p.string().c_str());
    }
  }

  for (Instance& in : instances) {
    for (int seed = 1; seed <= trials; ++seed) {
      humanoid::PlannerOptions o;  // star routes, the default search
      o.elimination_draws = elimination_draws;
      o.seed = static_cast<std::uint64_t>(seed);
      o.time_limit = time_limit;
      const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(hubo, in.scenario, o);
      ++in.trials;
      const humanoid::SamplerCounters& c = out.counters;
      const double samples = static_cast<double>(c.pick + c.place + c.press + c.move);
      std::fprintf(stderr, "  %s seed %d: %s, %.2f s, %llu actions, %.0f samples, %zu expansions\n", in.name.c_str(),
                   seed, out.solved() ? "solved" : out.plan.reason.c_str(), out.plan.stats.planning_time_s,
                   static_cast<unsigned long long>(out.plan.stats.plan_length), samples, out.search.expansions);
      if (!out.solved()) {
        // How far the search got: the relaxed-plan heuristic at the start and the best reached.
        std::fprintf(stderr, "    h_FF %.0f at the start, best %.0f\n", out.search.initial_h, out.search.best_h);
        in.failures.push_back(out.plan.reason);
        in.seconds_all.push_back(std::max(out.plan.stats.planning_time_s, time_limit));
        continue;
      }
      const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(hubo, in.scenario, out.plan, {}, fcl_only);
      if (!report.valid()) {
        std::fprintf(stderr, "bench_growth: %s seed %d: the plan is INVALID (%zu violations)\n", in.name.c_str(), seed,
                     report.violations.size());
        for (const auto& v : report.violations) std::fprintf(stderr, "    %s\n", v.describe().c_str());
        return 1;
      }
      ++in.solved;
      const double t = out.plan.stats.planning_time_s;
      in.seconds.push_back(t);
      in.seconds_all.push_back(t);
      in.length.push_back(static_cast<double>(out.plan.stats.plan_length));
      in.samples.push_back(samples);
      in.route_calls.push_back(static_cast<double>(c.route_calls));
      in.expansions.push_back(static_cast<double>(out.search.expansions));
      in.ms_per_expansion.push_back(out.search.expansions ? 1000.0 * t / static_cast<double>(out.search.expansions)
                                                          : -1.0);
    }
    const std::string key = "growth_" + in.name;
    bench::figure((key + "_success").c_str(), 100.0 * in.solved / in.trials);
    bench::figure((key + "_median_s").c_str(), in.median_s());
    bench::figure((key + "_median_s_all_seeds").c_str(), bench::median(in.seconds_all));
    bench::figure((key + "_plan_length").c_str(), in.median_length());
    bench::figure((key + "_min_plan_length").c_str(), min_plan_length(in.family, in.size));
    if (in.solved > 0)
      bench::figure((key + "_length_over_min").c_str(), in.median_length() / min_plan_length(in.family, in.size));
    bench::figure((key + "_samples").c_str(), bench::median(in.samples));
    bench::figure((key + "_route_calls").c_str(), bench::median(in.route_calls));
    bench::figure((key + "_expansions").c_str(), bench::median(in.expansions));
    bench::figure((key + "_ms_per_expansion").c_str(), bench::median(in.ms_per_expansion));
    std::fflush(stdout);
  }

  // The table (medians over the solved seeds; time limit per run: --time-limit).
  std::printf("\n%-11s %8s %18s %10s %7s %5s %8s %8s %7s %10s %9s\n", "instance", "success", "time median (MAD)",
              "all seeds", "length", "min", "len/min", "samples", "routes", "expansions", "ms/exp");
  for (const Instance& in : instances) {
    char time[64] = "-", length[16] = "-", samples[16] = "-", routes[16] = "-", exps[16] = "-", per[16] = "-";
    if (in.solved > 0) {
      std::snprintf(time, sizeof time, "%.2f (%.2f) s", in.median_s(), bench::mad(in.seconds));
      std::snprintf(length, sizeof length, "%.0f", in.median_length());
      std::snprintf(samples, sizeof samples, "%.0f", bench::median(in.samples));
      std::snprintf(routes, sizeof routes, "%.0f", bench::median(in.route_calls));
      std::snprintf(exps, sizeof exps, "%.0f", bench::median(in.expansions));
      std::snprintf(per, sizeof per, "%.1f", bench::median(in.ms_per_expansion));
    }
    // A timed-out seed's own time is unknown but beyond the limit, so beyond every solved time:
    // the median over all seeds is exact while fewer than half the seeds failed, else a bound.
    char all[32];
    const bool bound = in.trials - in.solved >= (in.trials + 1) / 2;
    std::snprintf(all, sizeof all, "%s%.2f s", bound ? ">=" : "", bench::median(in.seconds_all));
    char ratio[16] = "-";
    if (in.solved > 0) std::snprintf(ratio, sizeof ratio, "%.2f", in.median_length() / min_plan_length(in.family, in.size));
    std::printf("%-11s %7.0f%% %18s %10s %7s %5d %8s %8s %7s %10s %9s\n", in.name.c_str(), 100.0 * in.solved / in.trials, time,
                all, length, min_plan_length(in.family, in.size), ratio, samples, routes, exps, per);
  }
  for (const Instance& in : instances)
    if (!in.failures.empty())
      std::printf("  %s: %zu not solved (first: %s)\n", in.name.c_str(), in.failures.size(), in.failures.front().c_str());
  std::printf("min: the fewest actions that can solve the instance\n");
  for (const std::string& fam : families) std::printf("  %s\n", min_plan_length_rule(fam));
  std::printf("\n");

  // Least squares of median time against median plan length over the solved instances.
  std::vector<std::string> fits = families;
  if (families.size() > 1) fits.push_back("all");
  for (const std::string& fam : fits) {
    const Fit f = fit_family(instances, fam);
    if (!f.ok) {
      std::fprintf(stderr, "bench_growth: %s: fewer than two solved instances of distinct plan length, no fit\n",
                   fam.c_str());
      continue;
    }
    bench::figure(("growth_" + fam + "_seconds_per_action").c_str(), f.a);
    bench::figure(("growth_" + fam + "_intercept_s").c_str(), f.b);
    if (f.log_ok) bench::figure(("growth_" + fam + "_loglog_slope").c_str(), f.slope);
    bench::figure(("growth_" + fam + "_fit_points").c_str(), static_cast<double>(f.points));
    // Against the instance's size (blue blocks N, gates K): the slope the growth aim is stated in.
    if (fam != "all") {
      std::vector<double> lx, ly;
      for (const Instance& in : instances)
        if (in.family == fam && in.solved > 0 && in.median_s() > 0)
          lx.push_back(std::log(static_cast<double>(in.size))), ly.push_back(std::log(in.median_s()));
      double slope = 0, c = 0;
      if (fit_line(lx, ly, slope, c)) bench::figure(("growth_" + fam + "_loglog_slope_size").c_str(), slope);
    }
  }

  if (!svg_path.empty()) {
    svg_file << render_svg(instances, families, trials, time_limit);
    svg_file.close();
    if (!svg_file) {
      std::fprintf(stderr, "bench_growth: cannot write %s\n", svg_path.c_str());
      return 2;
    }
    std::fprintf(stderr, "  wrote %s\n", svg_path.c_str());
  }
  return 0;
}
