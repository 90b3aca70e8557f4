#pragma once
// The definitions of io/svg.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/io.cpp).
#include "htamp/io/svg.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>

#include "htamp/io/detail/markup.hpp"

namespace htamp::io {

HTAMP_DECL std::vector<Stage> plan_stages(const Plan& p) {
  std::vector<Stage> stages;
  stages.push_back({"start", {}, 0});
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < p.actions.size(); ++i) {
    pending.push_back(i);
    if (is_move(p.actions[i])) continue;
    std::string title(action_type(p.actions[i]));
    std::visit(
        [&](const auto& x) {
          if constexpr (requires { x.button; }) title += " " + x.button;
          else if constexpr (requires { x.table; }) title += " " + x.object + " on " + x.table;
          else if constexpr (requires { x.object; }) title += " " + x.object;
        },
        p.actions[i]);
    stages.push_back({std::move(title), std::move(pending), i + 1});
    pending.clear();
  }
  if (!pending.empty()) {
    const bool holding = std::any_of(pending.begin(), pending.end(), [&](std::size_t i) {
      return std::holds_alternative<MoveHoldingAction>(p.actions[i]);
    });
    stages.push_back({holding ? "walk holding" : "walk", pending, pending.back() + 1});
  }
  return stages;
}

}  // namespace htamp::io

namespace htamp::io::detail {

/// Fixed-point with up to 2 decimals, trailing zeros dropped: deterministic and compact.
inline std::string num(double v) {
  if (!std::isfinite(v)) v = 0;
  if (std::abs(v) < 0.005) v = 0;  // no "-0"
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  std::string s(buf, r.ptr);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  return s;
}

/// World (x, y) to panel pixels: x right, y up (so the SVG's y is flipped).
struct PanelFrame {
  double ox = 0, oy = 0, scale = 1, min_x = 0, max_y = 0;
  double px(double x) const { return ox + (x - min_x) * scale; }
  double py(double y) const { return oy + (max_y - y) * scale; }
  std::string pt(const Vector2& p) const { return num(px(p.x())) + "," + num(py(p.y())); }
};

inline std::string polygon(const PanelFrame& f, const Rect2& r, std::string_view cls,
                           std::string_view attrs) {
  std::string s = "<polygon class=\"" + std::string(cls) + "\" points=\"";
  const auto c = r.corners();
  for (std::size_t i = 0; i < 4; ++i) s += (i ? " " : "") + f.pt(c[i]);
  return s + "\" " + std::string(attrs) + "/>\n";
}

inline std::string label(double x, double y, std::string_view text, std::string_view cls,
                         double size) {
  return "<text class=\"" + std::string(cls) + "\" x=\"" + num(x) + "\" y=\"" + num(y) +
         "\" font-size=\"" + num(size) + "\" text-anchor=\"middle\">" + xml_escape(text) + "</text>\n";
}

inline std::string css_color(const std::string& c) {
  // The reader allows only names and #hex; C++-built scenarios are checked the same way here.
  bool ok = !c.empty() && c.size() <= 32;
  for (char ch : c) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '#');
  return ok ? c : "gray";
}

}  // namespace htamp::io::detail

namespace htamp::io {

HTAMP_DECL std::string render_svg(const Scenario& sc, const Plan& plan, const SvgOptions& opt) {
  using detail::num;
  const std::vector<WorldState> states = states_along(sc, plan);
  const std::vector<Stage> stages = plan_stages(plan);

  const double margin_m = 0.25;
  const double room_w = sc.room.max.x() - sc.room.min.x() + 2 * margin_m;
  const double room_h = sc.room.max.y() - sc.room.min.y() + 2 * margin_m;
  const double scale = opt.panel_width_px / std::max(room_w, 1e-3);
  const double panel_w = opt.panel_width_px, panel_h = room_h * scale;
  const double title_h = 26, gap = 14, header_h = 34, legend_h = opt.legend ? 34 : 0;
  const std::size_t cols = std::max<std::size_t>(1, std::min(opt.columns, stages.size()));
  const std::size_t rows = (stages.size() + cols - 1) / cols;
  static constexpr std::string_view legend_texts[] = {
      "left foot",     "right foot",      "force field on", "force field off", "button active",
      "button inactive", "robot / stance", "route",         "route holding"};
  double legend_w = gap;
  for (std::string_view t : legend_texts) legend_w += 30 + 7.0 * static_cast<double>(t.size());
  // Wide enough for the one-row legend even with a single panel.
  const double width = std::max(gap + static_cast<double>(cols) * (panel_w + gap), opt.legend ? legend_w + gap : 0.0);
  const double height = header_h + rows * (title_h + panel_h + gap) + legend_h + gap;
  const double font = 13;

  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
         num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
         "\" font-family=\"sans-serif\">\n";
  out += "<defs>\n"
         "<pattern id=\"hatch\" patternUnits=\"userSpaceOnUse\" width=\"8\" height=\"8\" "
         "patternTransform=\"rotate(45)\"><rect width=\"8\" height=\"8\" fill=\"#f3c6f3\"/>"
         "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" stroke=\"#b000b0\" stroke-width=\"3\"/></pattern>\n"
         "</defs>\n";
  out += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" +
         num(height) + "\" fill=\"white\"/>\n";
  std::string header = !opt.header.empty() ? opt.header : "scenario " + sc.name + " - " +
                       (plan.solved ? "solved, " + std::to_string(plan.actions.size()) + " actions"
                                    : "not solved: " + plan.reason) +
                       " - strategy " + plan.strategy + ", seed " + std::to_string(plan.seed);
  out += "<text class=\"header\" x=\"" + num(gap) + "\" y=\"22\" font-size=\"16\" font-weight=\"bold\">" +
         detail::xml_escape(header) + "</text>\n";

  const double robot_r = plan.walking_geometry.radius ? *plan.walking_geometry.radius : opt.fallback_robot_radius;

  for (std::size_t k = 0; k < stages.size(); ++k) {
    const Stage& st = stages[k];
    const WorldState& w = states[st.state];
    const double x0 = gap + static_cast<double>(k % cols) * (panel_w + gap);
    const double y0 = header_h + static_cast<double>(k / cols) * (title_h + panel_h + gap);
    detail::PanelFrame f{x0, y0 + title_h, scale, sc.room.min.x() - margin_m, sc.room.max.y() + margin_m};

    out += "<g class=\"panel\" id=\"panel-" + std::to_string(k) + "\">\n";
    out += "<text class=\"title\" x=\"" + num(x0) + "\" y=\"" + num(y0 + 18) + "\" font-size=\"" +
           num(font + 1) + "\">" + detail::xml_escape("(" + std::to_string(k + 1) + ") " + st.title) +
           "</text>\n";
    out += "<rect class=\"frame\" x=\"" + num(x0) + "\" y=\"" + num(y0 + title_h) + "\" width=\"" +
           num(panel_w) + "\" height=\"" + num(panel_h) + "\" fill=\"#e6e6e6\" stroke=\"#999\"/>\n";
    // Room floor inside the walls.
    out += "<rect class=\"room\" x=\"" + num(f.px(sc.room.min.x())) + "\" y=\"" + num(f.py(sc.room.max.y())) +
           "\" width=\"" + num((sc.room.max.x() - sc.room.min.x()) * scale) + "\" height=\"" +
           num((sc.room.max.y() - sc.room.min.y()) * scale) +
           "\" fill=\"#fbfbf7\" stroke=\"#222\" stroke-width=\"3\"/>\n";

    for (const ObstacleSpec& o : sc.obstacles)
      out += detail::polygon(f, footprint(o), "obstacle", "fill=\"#7a7a7a\" stroke=\"#444\"");
    for (const ForceFieldSpec& ff : sc.force_fields) {
      auto it = w.force_fields.find(ff.name);
      const bool on = it != w.force_fields.end() && it->second;
      out += detail::polygon(f, footprint(ff), on ? "field enabled" : "field disabled",
                             on ? "fill=\"url(#hatch)\" stroke=\"#b000b0\" stroke-width=\"2\""
                                : "fill=\"none\" stroke=\"#b000b0\" stroke-width=\"1.5\" stroke-dasharray=\"5,4\"");
    }
    for (const TableSpec& t : sc.tables) {
      out += detail::polygon(f, table_top(t), "table", "fill=\"#d9b77e\" stroke=\"#7b5a2a\" stroke-width=\"1.5\"");
      // Label under the table, where it hides no block.
      double low = 1e300;
      for (const Vector2& c : table_top(t).corners()) low = std::min(low, c.y());
      out += detail::label(f.px(t.pose.x), f.py(low) + font, t.name, "table-label", font - 2);
    }
    for (const ButtonSpec& b : sc.buttons) {
      auto it = w.buttons.find(b.name);
      const bool active = it != w.buttons.end() && it->second == ButtonState::Active;
      out += "<circle class=\"button " + std::string(active ? "active" : "inactive") + "\" cx=\"" +
             num(f.px(b.position.x())) + "\" cy=\"" + num(f.py(b.position.y())) + "\" r=\"" +
             num(std::max(4.0, 0.07 * scale)) + "\" fill=\"" + (active ? "#d62728" : "white") +
             "\" stroke=\"#d62728\" stroke-width=\"2\"/>\n";
      out += detail::label(f.px(b.position.x()), f.py(b.position.y()) - std::max(4.0, 0.07 * scale) - 3,
                           b.name, "button-label", font - 3);
    }
    // Routes and footsteps of this stage's moves.
    for (std::size_t ai : st.actions) {
      const Action& a = plan.actions[ai];
      if (const auto* r = route_of(a)) {
        const bool holding = std::holds_alternative<MoveHoldingAction>(a);
        std::string pts;
        for (std::size_t i = 0; i < r->size(); ++i) pts += (i ? " " : "") + f.pt({(*r)[i].x, (*r)[i].y});
        out += "<polyline class=\"route" + std::string(holding ? " holding" : "") + "\" points=\"" + pts +
               "\" fill=\"none\" stroke=\"" + (holding ? "#e67e00" : "#1f5fbf") +
               "\" stroke-width=\"2.5\"" + (holding ? " stroke-dasharray=\"8,4\"" : "") + "/>\n";
        for (const Footstep& fs : plan.footsteps) {
          if (fs.action != ai) continue;
          const bool left = fs.foot == Side::left;
          out += detail::polygon(f, footprint(Vector3(opt.foot_length, opt.foot_width, 0), fs.pose),
                                 left ? "footstep left" : "footstep right",
                                 left ? "fill=\"#4c9a2a\" fill-opacity=\"0.75\" stroke=\"#2d5c19\""
                                      : "fill=\"#e0a030\" fill-opacity=\"0.75\" stroke=\"#8a5d10\"");
        }
      }
    }
    // Objects in this stage's end state (the held one drawn with a heavy outline).
    for (const ObjectSpec& o : sc.objects) {
      auto it = w.objects.find(o.name);
      if (it == w.objects.end()) continue;
      const bool held = it->second.on.empty();
      // Blocks are a few centimetres: draw them at least 5 px wide so they stay visible
      // (blocks 8 cm apart still show a gap at the default scale).
      const double grow = std::max(1.0, 5.0 / (std::min(o.size.x(), o.size.y()) * scale));
      out += detail::polygon(f, footprint(Vector3(o.size.x() * grow, o.size.y() * grow, o.size.z()), it->second.pose),
                             held ? "object held" : "object",
                             "fill=\"" + detail::css_color(o.color) + "\" stroke=\"" + (held ? "#000" : "#333") +
                                 "\" stroke-width=\"" + (held ? "2.5" : "0.8") + "\"");
    }
    // The robot: at its stance for a standing stage, at the stage's end pose otherwise.
    const Pose2 robot = w.robot;
    const std::string rcls = st.actions.empty() ? "robot start" : "stance";
    if (plan.walking_geometry.box) {
      const auto& bx = *plan.walking_geometry.box;
      out += detail::polygon(f, footprint(Vector3(bx[0], bx[1], 0), robot), rcls,
                             "fill=\"#1f5fbf\" fill-opacity=\"0.15\" stroke=\"#1f5fbf\" stroke-width=\"2\"");
    } else {
      out += "<circle class=\"" + rcls + "\" cx=\"" + num(f.px(robot.x)) + "\" cy=\"" + num(f.py(robot.y)) +
             "\" r=\"" + num(robot_r * scale) +
             "\" fill=\"#1f5fbf\" fill-opacity=\"0.15\" stroke=\"#1f5fbf\" stroke-width=\"2\"/>\n";
    }
    const Vector2 tip(robot.x + std::cos(robot.yaw) * robot_r, robot.y + std::sin(robot.yaw) * robot_r);
    out += "<line class=\"heading\" x1=\"" + num(f.px(robot.x)) + "\" y1=\"" + num(f.py(robot.y)) + "\" x2=\"" +
           num(f.px(tip.x())) + "\" y2=\"" + num(f.py(tip.y())) + "\" stroke=\"#1f5fbf\" stroke-width=\"2.5\"/>\n";
    out += "</g>\n";
  }

  if (opt.legend) {
    const double y = height - legend_h;
    double x = gap;
    auto swatch = [&](std::string_view shape, std::string_view text) {
      out += std::string(shape);
      out += "<text x=\"" + num(x + 22) + "\" y=\"" + num(y + 14) + "\" font-size=\"12\">" +
             detail::xml_escape(text) + "</text>\n";
      x += 30 + 7.0 * static_cast<double>(text.size());
    };
    out += "<g class=\"legend\">\n";
    auto box = [&](std::string_view attrs) {
      return "<rect x=\"" + num(x) + "\" y=\"" + num(y + 3) + "\" width=\"16\" height=\"12\" " + std::string(attrs) + "/>";
    };
    swatch(box("fill=\"#4c9a2a\" stroke=\"#2d5c19\""), legend_texts[0]);
    swatch(box("fill=\"#e0a030\" stroke=\"#8a5d10\""), legend_texts[1]);
    swatch(box("fill=\"url(#hatch)\" stroke=\"#b000b0\""), legend_texts[2]);
    swatch(box("fill=\"none\" stroke=\"#b000b0\" stroke-dasharray=\"4,3\""), legend_texts[3]);
    swatch(box("fill=\"#d62728\""), legend_texts[4]);
    swatch(box("fill=\"white\" stroke=\"#d62728\""), legend_texts[5]);
    swatch(box("fill=\"#1f5fbf\" fill-opacity=\"0.15\" stroke=\"#1f5fbf\""), legend_texts[6]);
    swatch("<line x1=\"" + num(x) + "\" y1=\"" + num(y + 9) + "\" x2=\"" + num(x + 16) + "\" y2=\"" + num(y + 9) +
               "\" stroke=\"#1f5fbf\" stroke-width=\"2.5\"/>",
           legend_texts[7]);
    swatch("<line x1=\"" + num(x) + "\" y1=\"" + num(y + 9) + "\" x2=\"" + num(x + 16) + "\" y2=\"" + num(y + 9) +
               "\" stroke=\"#e67e00\" stroke-width=\"2.5\" stroke-dasharray=\"5,3\"/>",
           legend_texts[8]);
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

HTAMP_DECL std::string render_scenario_svg(const Scenario& sc, SvgOptions opt) {
  Plan p;
  p.scenario = sc.name;
  p.solved = false;
  p.reason = "not planned";
  if (opt.header.empty()) opt.header = "scenario " + sc.name + " - start state";
  return render_svg(sc, p, opt);
}

}  // namespace htamp::io
