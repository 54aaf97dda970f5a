#include "render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "viridis.hpp"

namespace moro::picture {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGrey = 0.6;  // undefined (null) cells: #999999, neutral and not in viridis

struct Rgb {
  double r, g, b;
};

Rgb viridis(double t) {
  const long k = std::lround(std::clamp(t, 0.0, 1.0) * 255.0);
  return {kViridis[k][0], kViridis[k][1], kViridis[k][2]};
}

// How values become colours: viridis from the least to the greatest finite (scaled) value, or,
// for the rank, one colour per rank present, evenly spaced in viridis.
struct ColourScale {
  bool log = false;
  bool discrete = false;
  std::vector<long> ranks;  // discrete: the ranks present, ascending
  double lo = 0, hi = 0;    // continuous: range of the finite scaled values
  bool any_finite = false;
  bool any_null = false;
  bool any_nonpositive = false;  // log: values <= 0, drawn in the lowest colour

  // -inf for log of values <= 0.
  double scaled(double v) const { return !log ? v : v > 0 ? std::log10(v) : -INFINITY; }

  // Position in [0, 1] of a finite value; NaN for an undefined one.
  double position(double v) const {
    if (std::isnan(v)) return NAN;
    if (discrete) {
      if (ranks.size() < 2) return 0.5;
      const auto it = std::lower_bound(ranks.begin(), ranks.end(), std::lround(v));
      return static_cast<double>(it - ranks.begin()) / static_cast<double>(ranks.size() - 1);
    }
    const double s = scaled(v);
    if (s == -INFINITY) return 0;
    return hi > lo ? (s - lo) / (hi - lo) : 0.5;
  }

  Rgb colour(double v) const {
    const double t = position(v);
    return std::isnan(t) ? Rgb{kGrey, kGrey, kGrey} : viridis(t);
  }
};

ColourScale make_scale(const MapDocument& d, bool log) {
  ColourScale s;
  s.discrete = d.measure == "rank";
  s.log = log && !s.discrete;
  bool first = true;
  for (double v : d.values) {
    if (std::isnan(v)) {
      s.any_null = true;
      continue;
    }
    if (s.discrete) {
      s.ranks.push_back(std::lround(v));
      s.any_finite = true;
      continue;
    }
    const double x = s.scaled(v);
    if (x == -INFINITY) {
      s.any_nonpositive = true;
      continue;
    }
    s.any_finite = true;
    s.lo = first ? x : std::min(s.lo, x);
    s.hi = first ? x : std::max(s.hi, x);
    first = false;
  }
  std::sort(s.ranks.begin(), s.ranks.end());
  s.ranks.erase(std::unique(s.ranks.begin(), s.ranks.end()), s.ranks.end());
  return s;
}

struct Tick {
  double value;
  std::string label;
};

// A tick label with as many significant digits as the step needs; a true minus sign.
std::string number_label(double v, double step) {
  if (std::fabs(v) < step * 1e-9) return "0";
  char buf[64];
  if (std::fabs(v) < 1e5 && step >= 1e-4) {
    // Fixed notation with the decimals of the (1-2-5 or whole) step: 0.5 -> 1, 0.05 -> 2, 45 -> 0.
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    const std::string s = buf;
    return s[0] == '-' ? "\u2212" + s.substr(1) : s;
  }
  const int sig = std::clamp(
      static_cast<int>(std::floor(std::log10(std::fabs(v))) - std::floor(std::log10(step) + 1e-9)) +
          1,
      1, 15);
  std::snprintf(buf, sizeof buf, "%.*g", sig, v);
  std::string s = buf;
  // "1e+05" -> "1e5", "2e-04" -> "2e-4".
  const size_t e = s.find('e');
  if (e != std::string::npos) {
    std::string mant = s.substr(0, e), exp = s.substr(e + 1);
    const bool neg = exp[0] == '-';
    exp = exp.substr(exp[0] == '-' || exp[0] == '+' ? 1 : 0);
    exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
    s = mant + "e" + (neg ? "-" : "") + exp;
  }
  if (s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

// k pi / den as "0", "π", "−3π/4", ...
std::string pi_label(long k, long den) {
  if (k == 0) return "0";
  const long g = std::gcd(std::labs(k), den);
  const long num = k / g, d = den / g;
  std::string s = num < 0 ? "\u2212" : "";
  if (std::labs(num) != 1) s += std::to_string(std::labs(num));
  s += "\u03c0";
  if (d != 1) s += "/" + std::to_string(d);
  return s;
}

std::vector<Tick> ticks_with_step(double lo, double hi, double step, bool pi, long pi_den) {
  std::vector<Tick> out;
  // Out of range for the tick counter (or an overflowing range): no ticks rather than garbage.
  if (!(step > 0) || !std::isfinite(lo / step) || !std::isfinite(hi / step) ||
      std::fabs(lo / step) > 1e15 || std::fabs(hi / step) > 1e15)
    return out;
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last && out.size() < 200; ++k) {
    const double v = static_cast<double>(k) * step;
    if (pi) {
      const long num = static_cast<long>(std::lround(step / (kPi / static_cast<double>(pi_den))));
      out.push_back({v, pi_label(k * num, pi_den)});
    } else {
      out.push_back({v, number_label(v, step)});
    }
  }
  return out;
}

// At most about `max_ticks` ticks in [lo, hi] (lo < hi) at 1-2-5 steps; for angles, multiples
// of π/4 (rad) or of 15° (deg) where the range is wide enough for them.
std::vector<Tick> axis_ticks(double lo, double hi, const std::string& unit, int max_ticks) {
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return {};
  max_ticks = std::max(max_ticks, 2);
  if (unit == "rad" && span >= kPi / 2) {
    for (double mult : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0}) {
      const double step = mult * kPi;
      if (span / step <= max_ticks)
        return ticks_with_step(lo, hi, step, true, mult < 1 ? static_cast<long>(1 / mult) : 1);
    }
  }
  if (unit == "deg" && span >= 90) {
    for (double step : {15.0, 30.0, 45.0, 90.0, 180.0, 360.0})
      if (span / step <= max_ticks) return ticks_with_step(lo, hi, step, false, 1);
  }
  const double raw = span / max_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw * (1 - 1e-9)) {
      step = m * mag;
      break;
    }
  return ticks_with_step(lo, hi, step, false, 1);
}

// Text with the toy API: DejaVu Sans, positioned by anchor (0 left/top .. 1 right/bottom).
struct Text {
  cairo_t* cr;
  void font(double size, bool bold = false) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
  }
  double width(const std::string& s) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    return e.x_advance;
  }
  // The size at which `s` fits in `max_width`, at most `size`.
  double fit(const std::string& s, double size, double max_width, bool bold = false) {
    font(size, bold);
    const double w = width(s);
    return w > max_width && w > 0 ? size * max_width / w : size;
  }
  // Draws s with its horizontal anchor ax at x and its vertical middle at y.
  void draw(const std::string& s, double x, double y, double ax) {
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    cairo_move_to(cr, x - ax * width(s), y + (fe.ascent - fe.descent) / 2);
    cairo_show_text(cr, s.c_str());
  }
  // The same, turned a quarter counter-clockwise (reading upwards), centred on (x, y).
  void draw_up(const std::string& s, double x, double y) {
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -kPi / 2);
    draw(s, 0, 0, 0.5);
    cairo_restore(cr);
  }
};

void set_rgb(cairo_t* cr, Rgb c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  if (s == "-0") s = "0";
  if (s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

// The title in two parts, "ROBOT: MEASURE of task (...)" and "at TARGET, FRAME frame", put on
// one line where they fit at a legible size, else on two.
std::array<std::string, 2> title_parts(const MapDocument& d, bool log) {
  std::string task;
  for (const std::string& t : d.task) task += (task.empty() ? "" : ", ") + t;
  std::string target = d.target == "tool"  ? "the tool"
                       : d.target == "com" ? "the centre of mass"
                                           : d.target;
  if (!d.point.empty()) {
    std::string p;
    for (double v : d.point) p += (p.empty() ? "" : ", ") + short_number(v);
    target += " (" + p + ")";
  }
  if (!d.link.empty()) target += " of link " + d.link;
  return {d.robot + ": " + d.measure + (log ? " (log10)" : "") + " of task (" + task + ")",
          "at " + target + ", " + d.frame + " frame"};
}

std::string axis_label(const MapDocument& d, int k) {
  std::string s = d.over[k];
  if (!d.names[k].empty()) s += " (" + d.names[k] + ")";
  return s + " [" + d.units[k] + "]";
}

// Where the cells of one axis lie: each grid value the centre of its cell, the plot clipped to
// the range of the values (half cells at the borders: no colour beyond the range mapped).
struct AxisCells {
  double lo, hi;  // the plotted range, lo < hi: the first and last value (one value: +-0.5)
  double half;    // half a cell
  bool descending;
};

AxisCells cells(const std::vector<double>& v) {
  const double a = std::min(v.front(), v.back()), b = std::max(v.front(), v.back());
  if (v.size() < 2) return {a - 0.5, b + 0.5, 0.5, false};
  const double half = (b - a) / static_cast<double>(v.size() - 1) / 2;
  return {a, b, half, v.back() < v.front()};
}

enum class LegendKind { Singular, Undefined, NonPositive };

}  // namespace

void render_map(cairo_t* cr, const MapDocument& d, const RenderOptions& o) {
  const double W = o.width, H = o.height;
  const ColourScale scale = make_scale(d, o.log_scale);
  Text text{cr};
  // Text scales a little slower than the picture, so that small pictures stay legible.
  const double fs = std::clamp(13.0 * std::pow(std::min(W / 800, H / 600), 0.6), 4.0, 28.0);
  const double pad = fs * 0.6, tick_len = fs * 0.35, line = fs * 1.25;
  const double lw = std::max(0.6, fs / 13);

  struct TitleLine {
    std::string text;
    double size;
    bool bold;
  };
  std::vector<TitleLine> titles;
  const std::array<std::string, 2> parts = title_parts(d, scale.log);
  const std::string whole = parts[0] + " " + parts[1];
  const double whole_size = text.fit(whole, fs * 1.1, W - 2 * pad, true);
  if (whole_size >= fs * 0.9) {
    titles.push_back({whole, whole_size, true});
  } else {
    for (const std::string& part : parts)
      titles.push_back({part, text.fit(part, fs * 1.1, W - 2 * pad, true), true});
  }
  const std::string fixed = fixed_joints_line(d);
  if (!fixed.empty()) titles.push_back({fixed, text.fit(fixed, fs, W - 2 * pad), false});
  double top = pad + pad * 0.8;
  for (const TitleLine& t : titles) top += t.size * 1.25;

  std::vector<LegendKind> legend;
  if (!d.segments.empty()) legend.push_back(LegendKind::Singular);
  if (scale.any_null) legend.push_back(LegendKind::Undefined);
  if (scale.any_nonpositive) legend.push_back(LegendKind::NonPositive);
  const double bottom = tick_len + pad * 0.3 + line + pad * 0.3 + line +
                        (legend.empty() ? 0 : pad * 0.4 + line) + pad;
  const double ph_est = std::max(10.0, H - top - bottom);

  // Colour-bar ticks (their widths set the right margin).
  text.font(fs);
  std::vector<Tick> bar_ticks;
  if (scale.discrete) {
    for (long r : scale.ranks) bar_ticks.push_back({static_cast<double>(r), std::to_string(r)});
  } else if (scale.any_finite) {
    if (scale.hi > scale.lo)
      bar_ticks = axis_ticks(scale.lo, scale.hi, "", static_cast<int>(ph_est / (fs * 2.2)));
    else
      bar_ticks.push_back(
          {scale.lo, number_label(scale.lo, std::max(std::fabs(scale.lo) * 1e-6, 1e-300))});
  }
  double bar_label_w = 0;
  for (const Tick& t : bar_ticks) bar_label_w = std::max(bar_label_w, text.width(t.label));
  const double bar_w = std::max(6.0, fs * 1.2);
  const double right =
      pad * 1.5 + bar_w + tick_len + pad * 0.3 + bar_label_w + pad * 0.6 + line + pad;

  const AxisCells cx = cells(d.x), cy = cells(d.y);
  const std::vector<Tick> yt =
      axis_ticks(cy.lo, cy.hi, d.units[1], static_cast<int>(ph_est / (fs * 2.2)));
  double y_label_w = 0;
  for (const Tick& t : yt) y_label_w = std::max(y_label_w, text.width(t.label));
  const double left = pad + line + pad * 0.5 + y_label_w + pad * 0.3 + tick_len;

  const double px = left, py = top;
  const double pw = std::max(10.0, W - left - right), ph = std::max(10.0, H - top - bottom);
  std::vector<Tick> xt;
  for (int n = std::max(2, static_cast<int>(pw / (fs * 3))); n >= 2; --n) {
    xt = axis_ticks(cx.lo, cx.hi, d.units[0], n);
    double w = 0;
    for (const Tick& t : xt) w = std::max(w, text.width(t.label));
    if (static_cast<double>(xt.size()) * (w + fs) <= pw) break;
  }
  const auto X = [&](double v) { return px + (v - cx.lo) / (cx.hi - cx.lo) * pw; };
  const auto Y = [&](double v) { return py + ph - (v - cy.lo) / (cy.hi - cy.lo) * ph; };

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // The heat map: one image pixel per cell, scaled up without smoothing (crisp cells, and a
  // 400x400 grid stays 160000 pixels in SVG and PDF).
  const int nx = static_cast<int>(d.x.size()), ny = static_cast<int>(d.y.size());
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, nx, ny);
  if (cairo_surface_status(img) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(img);
    unsigned char* data = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int i = 0; i < ny; ++i)
      for (int j = 0; j < nx; ++j) {
        const Rgb c = scale.colour(d.values[static_cast<size_t>(i) * nx + j]);
        const int col = cx.descending ? nx - 1 - j : j;
        const int row = cy.descending ? i : ny - 1 - i;
        auto* p =
            reinterpret_cast<uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride) + col;
        *p = (static_cast<uint32_t>(std::lround(c.r * 255)) << 16) |
             (static_cast<uint32_t>(std::lround(c.g * 255)) << 8) |
             static_cast<uint32_t>(std::lround(c.b * 255));
      }
    cairo_surface_mark_dirty(img);
    cairo_save(cr);
    cairo_rectangle(cr, px, py, pw, ph);
    cairo_clip(cr);
    // The image spans the outer cells' edges, half a cell beyond the plotted range, clipped.
    const double ix0 = X(cx.lo - (nx > 1 ? cx.half : 0)), ix1 = X(cx.hi + (nx > 1 ? cx.half : 0));
    const double iy0 = Y(cy.hi + (ny > 1 ? cy.half : 0)), iy1 = Y(cy.lo - (ny > 1 ? cy.half : 0));
    cairo_translate(cr, ix0, iy0);
    cairo_scale(cr, (ix1 - ix0) / nx, (iy1 - iy0) / ny);
    cairo_set_source_surface(cr, img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
  }
  cairo_surface_destroy(img);

  // The singular set: white lines with a dark halo, visible on every viridis colour.
  const auto stroke_singular = [&](auto path) {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    path();
    cairo_set_source_rgba(cr, 0, 0, 0, 0.75);
    cairo_set_line_width(cr, 3.2 * lw);
    cairo_stroke_preserve(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 1.5 * lw);
    cairo_stroke(cr);
  };
  if (!d.segments.empty()) {
    cairo_save(cr);
    cairo_rectangle(cr, px, py, pw, ph);
    cairo_clip(cr);
    stroke_singular([&] {
      for (const auto& s : d.segments) {
        cairo_move_to(cr, X(s[0]), Y(s[1]));
        cairo_line_to(cr, X(s[2]), Y(s[3]));
      }
    });
    cairo_restore(cr);
  }

  // Frame and axes.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, lw);
  cairo_rectangle(cr, px, py, pw, ph);
  cairo_stroke(cr);
  text.font(fs);
  for (const Tick& t : xt) {
    const double x = X(t.value);
    cairo_move_to(cr, x, py + ph);
    cairo_line_to(cr, x, py + ph + tick_len);
    cairo_stroke(cr);
    text.draw(t.label, x, py + ph + tick_len + pad * 0.3 + line / 2, 0.5);
  }
  for (const Tick& t : yt) {
    const double y = Y(t.value);
    cairo_move_to(cr, px, y);
    cairo_line_to(cr, px - tick_len, y);
    cairo_stroke(cr);
    text.draw(t.label, px - tick_len - pad * 0.3, y, 1);
  }
  const std::string xl = axis_label(d, 0), yl = axis_label(d, 1);
  text.font(text.fit(xl, fs, pw));
  text.draw(xl, px + pw / 2, py + ph + tick_len + pad * 0.3 + line + pad * 0.3 + line / 2, 0.5);
  text.font(text.fit(yl, fs, ph));
  text.draw_up(yl, pad + line / 2, py + ph / 2);

  // Colour bar.
  const double bx = px + pw + pad * 1.5;
  if (scale.discrete && !scale.ranks.empty()) {
    const size_t n = scale.ranks.size();
    const double h = ph / static_cast<double>(n);
    text.font(fs);
    for (size_t k = 0; k < n; ++k) {
      const double y0 = py + ph - static_cast<double>(k + 1) * h;
      set_rgb(cr, scale.colour(static_cast<double>(scale.ranks[k])));
      cairo_rectangle(cr, bx, y0, bar_w, h);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, bx + bar_w, y0 + h / 2);
      cairo_line_to(cr, bx + bar_w + tick_len, y0 + h / 2);
      cairo_stroke(cr);
      text.draw(std::to_string(scale.ranks[k]), bx + bar_w + tick_len + pad * 0.3, y0 + h / 2, 0);
    }
  } else if (scale.any_finite) {
    const bool constant = !(scale.hi > scale.lo);
    if (constant) {
      set_rgb(cr, viridis(0.5));
      cairo_rectangle(cr, bx, py, bar_w, ph);
      cairo_fill(cr);
    } else {
      cairo_surface_t* bar = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 256);
      if (cairo_surface_status(bar) == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(bar);
        unsigned char* data = cairo_image_surface_get_data(bar);
        const int stride = cairo_image_surface_get_stride(bar);
        for (int r = 0; r < 256; ++r) {
          const double* c = kViridis[255 - r];
          *reinterpret_cast<uint32_t*>(data + r * stride) =
              (static_cast<uint32_t>(std::lround(c[0] * 255)) << 16) |
              (static_cast<uint32_t>(std::lround(c[1] * 255)) << 8) |
              static_cast<uint32_t>(std::lround(c[2] * 255));
        }
        cairo_surface_mark_dirty(bar);
        cairo_save(cr);
        cairo_rectangle(cr, bx, py, bar_w, ph);
        cairo_clip(cr);
        cairo_translate(cr, bx, py);
        cairo_scale(cr, bar_w, ph / 256);
        cairo_set_source_surface(cr, bar, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
        cairo_paint(cr);
        cairo_restore(cr);
      }
      cairo_surface_destroy(bar);
    }
    text.font(fs);
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (const Tick& t : bar_ticks) {
      const double y =
          constant ? py + ph / 2 : py + ph - (t.value - scale.lo) / (scale.hi - scale.lo) * ph;
      cairo_move_to(cr, bx + bar_w, y);
      cairo_line_to(cr, bx + bar_w + tick_len, y);
      cairo_stroke(cr);
      text.draw(t.label, bx + bar_w + tick_len + pad * 0.3, y, 0);
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, lw);
  cairo_rectangle(cr, bx, py, bar_w, ph);
  cairo_stroke(cr);
  const std::string bar_label = scale.log ? "log10 " + d.measure : d.measure;
  text.font(text.fit(bar_label, fs, ph));
  text.draw_up(bar_label, bx + bar_w + tick_len + pad * 0.3 + bar_label_w + pad * 0.6 + line / 2,
               py + ph / 2);

  // Legend: what is not in the colour bar.
  if (!legend.empty()) {
    const auto label = [](LegendKind k) -> std::string {
      switch (k) {
        case LegendKind::Singular:
          return "singular set";
        case LegendKind::Undefined:
          return "grey: undefined";
        case LegendKind::NonPositive:
          return "\u2264 0 shown as lowest";
      }
      return "";
    };
    double f = fs;
    const auto total = [&](double size) {
      text.font(size);
      double w = 0;
      for (LegendKind k : legend) w += size * 1.6 + size * 0.4 + text.width(label(k)) + size * 1.2;
      return w - size * 1.2;
    };
    if (total(f) > W - 2 * pad) f *= (W - 2 * pad) / total(f);
    double x = std::max(pad, px + pw / 2 - total(f) / 2);
    const double y = H - pad - line / 2;
    text.font(f);
    for (LegendKind k : legend) {
      const double sw = f * 1.6, sh = f * 0.8;
      if (k == LegendKind::Singular) {
        stroke_singular([&] {
          cairo_move_to(cr, x + lw * 2, y);
          cairo_line_to(cr, x + sw - lw * 2, y);
        });
      } else {
        set_rgb(cr, k == LegendKind::Undefined ? Rgb{kGrey, kGrey, kGrey} : viridis(0));
        cairo_rectangle(cr, x, y - sh / 2, sw, sh);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, lw * 0.6);
        cairo_stroke(cr);
      }
      cairo_set_source_rgb(cr, 0, 0, 0);
      text.draw(label(k), x + sw + f * 0.4, y, 0);
      x += sw + f * 0.4 + text.width(label(k)) + f * 1.2;
    }
  }

  // Title.
  cairo_set_source_rgb(cr, 0, 0, 0);
  double y = pad;
  for (const TitleLine& t : titles) {
    text.font(t.size, t.bold);
    text.draw(t.text, W / 2, y + t.size * 1.25 / 2, 0.5);
    y += t.size * 1.25;
  }
}

}  // namespace moro::picture
