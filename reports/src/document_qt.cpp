// Layout and drawing of reports with Qt (QtGui only, the offscreen platform): the one place
// in Rampart that draws. Pages are A4 at 72 units per inch, so every length here is in points.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <QBuffer>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <fmt/format.h>
#include <unistd.h>

#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>
#include <rampart/reports/document.h>

namespace rampart::reports {

namespace {

// Qt needs an application object for fonts; a report needs no display, so the offscreen
// platform is chosen here unless the user set one.
// Qt's notice that XDG_RUNTIME_DIR is unset (normal in batch jobs and CI) is noise in a
// command's output; every other Qt message is passed on.
QtMessageHandler previous_handler = nullptr;
void filter_qt_messages(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.contains("XDG_RUNTIME_DIR")) return;
  if (previous_handler) previous_handler(type, context, message);
}

void ensure_gui() {
  if (QGuiApplication::instance()) return;
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  previous_handler = qInstallMessageHandler(filter_qt_messages);
  static int argc = 1;
  static char name[] = "rampart";
  static char* argv[] = {name, nullptr};
  static QGuiApplication app(argc, argv);
}

QString q(const std::string& s) { return QString::fromStdString(s); }
QColor color(std::uint32_t rgb) { return QColor((rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff); }

QFont font(double pt, bool bold = false, bool italic = false) {
  QFont f("DejaVu Sans");
  f.setPointSizeF(pt);
  f.setBold(bold);
  f.setItalic(italic);
  return f;
}

// Markup x_{sub} and x^{sup} (or a single character after _ or ^) as pieces with a level.
struct Piece {
  QString text;
  int level;  // -1 sub, 0 normal, +1 sup
};

std::vector<Piece> parse_markup(const std::string& markup) {
  std::vector<Piece> out;
  const QString s = q(markup);
  QString cur;
  int i = 0;
  while (i < s.size()) {
    const QChar c = s[i];
    if ((c == '_' || c == '^') && i + 1 < s.size()) {
      if (!cur.isEmpty()) out.push_back({cur, 0}), cur.clear();
      const int level = c == '_' ? -1 : 1;
      if (s[i + 1] == '{') {
        const int end = s.indexOf('}', i + 2);
        const int stop = end < 0 ? s.size() : end;
        out.push_back({s.mid(i + 2, stop - i - 2), level});
        i = stop + 1;
      } else {
        out.push_back({QString(s[i + 1]), level});
        i += 2;
      }
      continue;
    }
    cur += c;
    ++i;
  }
  if (!cur.isEmpty()) out.push_back({cur, 0});
  return out;
}

// Metrics for the device drawn on: a PDF at 72 units per inch and a screen differ.
double rich_width(const std::string& markup, const QFont& base, QPaintDevice* device) {
  double w = 0;
  for (const auto& p : parse_markup(markup)) {
    QFont f = base;
    if (p.level != 0) f.setPointSizeF(base.pointSizeF() * 0.7);
    w += QFontMetricsF(f, device).horizontalAdvance(p.text);
  }
  return w;
}

// Draws markup with its baseline at (x, y); returns the width.
double draw_rich(QPainter& p, double x, double y, const std::string& markup, const QFont& base) {
  const double x0 = x;
  for (const auto& piece : parse_markup(markup)) {
    QFont f = base;
    double dy = 0;
    if (piece.level != 0) {
      f.setPointSizeF(base.pointSizeF() * 0.7);
      dy = piece.level < 0 ? 0.25 * base.pointSizeF() : -0.4 * base.pointSizeF();
    }
    p.setFont(f);
    p.drawText(QPointF(x, y + dy), piece.text);
    x += QFontMetricsF(f, p.device()).horizontalAdvance(piece.text);
  }
  p.setFont(base);
  return x - x0;
}

// 1, 2 or 5 × 10^k steps, about n of them over [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int n) {
  const double span = hi - lo;
  if (!(span > 0)) return {lo};
  const double raw = span / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

QString tick_label(double v) {
  const double a = std::abs(v);
  if (a == 0) return "0";
  if (a >= 1e5 || a < 1e-3) return q(fmt::format("{:.1e}", v));
  return q(fmt::format("{:g}", v));
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

void draw_plot(QPainter& p, const QRectF& box, const Plot& plot, double font_pt) {
  p.save();
  const QFont small = font(font_pt), title_font = font(font_pt * 1.15, true);
  const QFontMetricsF fm(small, p.device());
  Range xr, yr;
  for (const auto& s : plot.series) {
    for (double v : s.x) xr.add(plot.log_x && v <= 0 ? NAN : v);
    for (double v : s.y) yr.add(plot.log_y && v <= 0 ? NAN : v);
  }
  for (const auto& b : plot.bands) {
    for (double v : b.x) xr.add(v);
    for (double v : b.lo) yr.add(plot.log_y && v <= 0 ? NAN : v);
    for (double v : b.hi) yr.add(v);
  }
  for (const auto& a : plot.arrows) xr.add(a.x0), xr.add(a.x1), yr.add(a.y0), yr.add(a.y1);
  if (!(xr.hi > xr.lo)) xr = {xr.lo - 1, xr.lo + 1};
  if (!(yr.hi > yr.lo)) yr = {yr.lo - 1, yr.lo + 1};
  if (!std::isfinite(xr.lo)) xr = {0, 1};
  if (!std::isfinite(yr.lo)) yr = {0, 1};
  const auto tx = [&](double v) { return plot.log_x ? std::log10(v) : v; };
  const auto ty = [&](double v) { return plot.log_y ? std::log10(v) : v; };
  double x0 = plot.x_min ? tx(*plot.x_min) : tx(xr.lo), x1 = plot.x_max ? tx(*plot.x_max) : tx(xr.hi);
  double y0 = plot.y_min ? ty(*plot.y_min) : ty(yr.lo), y1 = plot.y_max ? ty(*plot.y_max) : ty(yr.hi);
  if (!plot.y_max && !plot.log_y) y1 += 0.05 * (y1 - y0);
  if (!plot.x_max && !plot.log_x) x1 += 0.04 * (x1 - x0);
  if (!plot.y_min && !plot.log_y && y0 > 0 && y0 < 0.3 * (y1 - y0)) y0 = 0;

  const double title_h = plot.title.empty() ? 0 : fm.height() * 1.6;
  const double left = fm.horizontalAdvance("−0000.0") + fm.height() * 1.6;
  const double bottom = fm.height() * 3.0;
  const QRectF area(box.left() + left, box.top() + title_h + fm.height() * 0.5, box.width() - left - fm.height(),
                    box.height() - title_h - bottom - fm.height() * 0.5);
  const auto px = [&](double v) { return area.left() + (tx(v) - x0) / (x1 - x0) * area.width(); };
  const auto py = [&](double v) { return area.bottom() - (ty(v) - y0) / (y1 - y0) * area.height(); };

  p.setPen(Qt::black);
  if (!plot.title.empty()) {
    draw_rich(p, box.left() + left, box.top() + fm.height() * 1.1, plot.title, title_font);
  }
  // Grid and ticks.
  p.setFont(small);
  const auto ticks = [&](double lo, double hi, bool log) {
    std::vector<double> t;
    if (log) {
      for (int e = static_cast<int>(std::floor(lo)); e <= static_cast<int>(std::ceil(hi)); ++e) {
        for (double m : {1.0, 2.0, 5.0}) {
          const double v = std::log10(m) + e;
          if (v >= lo - 1e-9 && v <= hi + 1e-9) t.push_back(std::pow(10.0, v));
        }
      }
    } else {
      t = nice_ticks(lo, hi, 6);
    }
    return t;
  };
  QPen grid(QColor(220, 220, 220), 0.5);
  QPen axis(Qt::black, 0.8);
  for (double v : ticks(x0, x1, plot.log_x)) {
    const double X = px(v);
    p.setPen(grid);
    p.drawLine(QPointF(X, area.top()), QPointF(X, area.bottom()));
    p.setPen(axis);
    p.drawLine(QPointF(X, area.bottom()), QPointF(X, area.bottom() + 3));
    const QString l = tick_label(v);
    p.drawText(QPointF(X - fm.horizontalAdvance(l) / 2, area.bottom() + 3 + fm.ascent() + 1), l);
  }
  for (double v : ticks(y0, y1, plot.log_y)) {
    const double Y = py(v);
    p.setPen(grid);
    p.drawLine(QPointF(area.left(), Y), QPointF(area.right(), Y));
    p.setPen(axis);
    p.drawLine(QPointF(area.left() - 3, Y), QPointF(area.left(), Y));
    const QString l = tick_label(v);
    p.drawText(QPointF(area.left() - 5 - fm.horizontalAdvance(l), Y + fm.ascent() / 2 - 1), l);
  }
  p.setPen(axis);
  p.drawRect(area);
  // Axis labels.
  const double xl_w = rich_width(plot.x_label, small, p.device());
  draw_rich(p, area.center().x() - xl_w / 2, area.bottom() + 3 + fm.height() * 2.2, plot.x_label, small);
  p.save();
  p.translate(box.left() + fm.height() * 0.9, area.center().y());
  p.rotate(-90);
  draw_rich(p, -rich_width(plot.y_label, small, p.device()) / 2, 0, plot.y_label, small);
  p.restore();

  p.setClipRect(area.adjusted(-1, -1, 1, 1));
  for (const auto& b : plot.bands) {
    QPainterPath path;
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      const QPointF pt(px(b.x[i]), py(b.hi[i]));
      i == 0 ? path.moveTo(pt) : path.lineTo(pt);
    }
    for (std::size_t i = b.x.size(); i-- > 0;) path.lineTo(QPointF(px(b.x[i]), py(b.lo[i])));
    path.closeSubpath();
    QColor c = color(b.rgb);
    c.setAlpha(60);
    p.fillPath(path, c);
  }
  for (const auto& s : plot.series) {
    QPen pen(color(s.rgb), s.width_pt);
    if (s.style == PlotSeries::Style::dashed) pen.setStyle(Qt::DashLine);
    p.setPen(pen);
    if (s.style == PlotSeries::Style::points) {
      p.setBrush(color(s.rgb));
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (std::isfinite(s.y[i]) && (!plot.log_y || s.y[i] > 0)) p.drawEllipse(QPointF(px(s.x[i]), py(s.y[i])), 2.6, 2.6);
      }
      p.setBrush(Qt::NoBrush);
      continue;
    }
    QPainterPath path;
    bool open = false;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i]) || (plot.log_y && s.y[i] <= 0) || (plot.log_x && s.x[i] <= 0)) {
        open = false;
        continue;
      }
      const QPointF pt(px(s.x[i]), py(s.y[i]));
      open ? path.lineTo(pt) : path.moveTo(pt);
      open = true;
    }
    p.drawPath(path);
  }
  for (const auto& a : plot.arrows) {
    const QPointF from(px(a.x0), py(a.y0)), to(px(a.x1), py(a.y1));
    p.setPen(QPen(color(a.rgb), 1.4));
    p.drawLine(from, to);
    const double ang = std::atan2(to.y() - from.y(), to.x() - from.x());
    const double L = font_pt * 0.9;
    QPainterPath head;
    head.moveTo(to);
    head.lineTo(to - QPointF(L * std::cos(ang - 0.4), L * std::sin(ang - 0.4)));
    head.lineTo(to - QPointF(L * std::cos(ang + 0.4), L * std::sin(ang + 0.4)));
    head.closeSubpath();
    p.fillPath(head, color(a.rgb));
    if (!a.label.empty()) {  // above the shaft, a third of the way from the head, inside the axes
      const double lw = rich_width(a.label, small, p.device());
      const double lx = std::max(area.left() + 2, std::min(to.x() + (from.x() - to.x()) / 3, area.right() - lw - 2));
      const double ly = std::min(from.y(), to.y()) - 3;
      // On a white ground, so lines of the plot under it do not strike through the text.
      p.fillRect(QRectF(lx - 1, ly - fm.ascent(), lw + 2, fm.ascent() + fm.descent() * 0.5), QColor(255, 255, 255, 220));
      draw_rich(p, lx, ly, a.label, small);
    }
  }
  p.setClipping(false);
  // Legend: top right inside the axes, on white.
  std::vector<std::pair<std::string, std::pair<std::uint32_t, int>>> entries;  // name, rgb, 0 line 1 dashed 2 points 3 band
  for (const auto& b : plot.bands) {
    if (!b.name.empty()) entries.push_back({b.name, {b.rgb, 3}});
  }
  for (const auto& s : plot.series) {
    if (!s.name.empty()) entries.push_back({s.name, {s.rgb, static_cast<int>(s.style)}});
  }
  if (!entries.empty()) {
    double w = 0;
    for (const auto& e : entries) w = std::max(w, rich_width(e.first, small, p.device()));
    const double row = fm.height() * 1.15, sw = font_pt * 2.2;
    const double lw = w + sw + 10, lh = row * entries.size() + 4;
    // The corner of the axes that covers the fewest drawn points.
    const QRectF corners[] = {QRectF(area.right() - lw - 4, area.top() + 4, lw, lh), QRectF(area.left() + 4, area.top() + 4, lw, lh),
                              QRectF(area.right() - lw - 4, area.bottom() - lh - 4, lw, lh),
                              QRectF(area.left() + 4, area.bottom() - lh - 4, lw, lh)};
    std::size_t best = 0, best_count = std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < 4; ++k) {
      std::size_t count = 0;
      for (const auto& s : plot.series) {
        for (std::size_t i = 0; i < s.x.size(); ++i) {
          if (std::isfinite(s.y[i]) && (!plot.log_y || s.y[i] > 0) && (!plot.log_x || s.x[i] > 0) &&
              corners[k].contains(QPointF(px(s.x[i]), py(s.y[i])))) {
            count += s.style == PlotSeries::Style::points ? 50 : 1;
          }
        }
      }
      if (count < best_count) best = k, best_count = count;
    }
    const QRectF lb = corners[best];
    p.setPen(QPen(QColor(180, 180, 180), 0.5));
    p.setBrush(QColor(255, 255, 255, 230));
    p.drawRect(lb);
    p.setBrush(Qt::NoBrush);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double y = lb.top() + 2 + row * (i + 0.5);
      const QColor c = color(entries[i].second.first);
      const int kind = entries[i].second.second;
      if (kind == 3) {
        QColor f = c;
        f.setAlpha(60);
        p.fillRect(QRectF(lb.left() + 4, y - row * 0.3, sw, row * 0.6), f);
      } else if (kind == 2) {
        p.setPen(c);
        p.setBrush(c);
        p.drawEllipse(QPointF(lb.left() + 4 + sw / 2, y), 2.6, 2.6);
        p.setBrush(Qt::NoBrush);
      } else {
        QPen pen(c, 1.4);
        if (kind == 1) pen.setStyle(Qt::DashLine);
        p.setPen(pen);
        p.drawLine(QPointF(lb.left() + 4, y), QPointF(lb.left() + 4 + sw, y));
      }
      p.setPen(Qt::black);
      draw_rich(p, lb.left() + 8 + sw, y + fm.ascent() / 2 - 1, entries[i].first, small);
    }
  }
  p.restore();
}

constexpr double mm = 72.0 / 25.4;

class PageWriter {
 public:
  PageWriter(QPdfWriter& w, QPainter& p, const Document& d) : writer_(w), p_(p), doc_(d) { start_page(); }

  double width() const { return page_w_ - 2 * margin_; }
  void need(double h) {
    if (y_ + h > page_h_ - margin_ - 12 * mm / 2) new_page();
  }
  void new_page() {
    writer_.newPage();
    start_page();
  }
  int pages() const { return page_; }

  double text_height(const QString& text, const QFont& f, double w) {
    p_.setFont(f);
    return p_.boundingRect(QRectF(0, 0, w, 1e6), Qt::TextWordWrap, text).height();
  }
  void text(const QString& text, const QFont& f, double indent = 0, QColor c = Qt::black) {
    const double h = text_height(text, f, width() - indent);
    need(h);
    p_.setPen(c);
    p_.setFont(f);
    p_.drawText(QRectF(margin_ + indent, y_, width() - indent, h), Qt::TextWordWrap, text);
    y_ += h;
  }
  void space(double pt) { y_ += pt; }

  void heading(const std::string& s) {
    need(90);  // a heading does not end a page: it keeps some of its section with it
    space(8);
    text(q(s), font(12.5, true));
    p_.setPen(QPen(QColor(120, 120, 120), 0.6));
    p_.drawLine(QPointF(margin_, y_ + 1), QPointF(margin_ + width(), y_ + 1));
    space(6);
  }
  void formula(const std::string& markup, const std::string& note) {
    const QFont f = font(10.5, false, false);
    const QFontMetricsF fm(f, p_.device());
    const double h = fm.height() * 1.4 + (note.empty() ? 0 : text_height(q(note), font(7.5), width() - 40));
    need(h);
    p_.setPen(Qt::black);
    draw_rich(p_, margin_ + 18, y_ + fm.ascent() + 2, markup, f);
    y_ += fm.height() * 1.3;
    if (!note.empty()) text(q(note), font(7.5, false, true), 36, QColor(90, 90, 90));
    space(3);
  }
  void bullets(const std::vector<std::string>& items) {
    for (const auto& it : items) {
      const double h = text_height(q(it), font(9.5), width() - 14);
      need(h);
      p_.setPen(Qt::black);
      p_.setFont(font(9.5));
      p_.drawText(QPointF(margin_ + 3, y_ + QFontMetricsF(font(9.5), p_.device()).ascent()), "•");
      text(q(it), font(9.5), 14);
      space(2);
    }
  }
  void table(const Table& t) {
    const std::size_t n = t.header.size();
    std::vector<double> wts = t.column_weights;
    if (wts.size() != n) wts.assign(n, 1.0);
    double sum = 0;
    for (double w : wts) sum += w;
    std::vector<double> cw;
    for (double w : wts) cw.push_back(w / sum * width());
    const QFont body = font(8.5), head = font(8.5, true);
    const auto row_height = [&](const std::vector<std::string>& cells, const QFont& f) {
      double h = 0;
      for (std::size_t c = 0; c < n && c < cells.size(); ++c) h = std::max(h, text_height(q(cells[c]), f, cw[c] - 6));
      return h + 5;
    };
    const auto draw_row = [&](const std::vector<std::string>& cells, const QFont& f, bool header) {
      const double h = row_height(cells, f);
      if (header) p_.fillRect(QRectF(margin_, y_, width(), h), QColor(235, 235, 235));
      double x = margin_;
      p_.setFont(f);
      p_.setPen(Qt::black);
      for (std::size_t c = 0; c < n && c < cells.size(); ++c) {
        // Numbers align right, text left.
        char* end = nullptr;
        const char* cs = cells[c].c_str();
        std::strtod(cs, &end);
        const bool numeric = !header && !cells[c].empty() && end != cs && *end == '\0';
        p_.drawText(QRectF(x + 3, y_ + 2.5, cw[c] - 6, h), Qt::TextWordWrap | (numeric ? Qt::AlignRight : Qt::AlignLeft), q(cells[c]));
        x += cw[c];
      }
      p_.setPen(QPen(QColor(200, 200, 200), 0.4));
      p_.drawLine(QPointF(margin_, y_ + h), QPointF(margin_ + width(), y_ + h));
      y_ += h;
    };
    need(row_height(t.header, head) + (t.rows.empty() ? 0 : row_height(t.rows[0], body)));
    draw_row(t.header, head, true);
    for (const auto& r : t.rows) {
      if (y_ + row_height(r, body) > page_h_ - margin_ - 6 * mm) {
        new_page();
        draw_row(t.header, head, true);
      }
      draw_row(r, body, false);
    }
    space(6);
  }
  void plot(const Plot& pl, double height_mm) {
    const double h = height_mm * mm;
    need(h);
    draw_plot(p_, QRectF(margin_, y_, width(), h), pl, 8.0);
    y_ += h + 6;
  }
  void title_block() {
    text(q(doc_.title), font(16, true));
    space(6);
    Table t;
    t.header = {"", ""};
    t.column_weights = {1.0, 3.2};
    for (const auto& [k, v] : doc_.title_block) t.rows.push_back({k, v});
    const QFont f = font(8.5);
    for (const auto& r : t.rows) {
      const double h = std::max(text_height(q(r[0]), font(8.5, true), width() * 0.23), text_height(q(r[1]), f, width() * 0.75)) + 4;
      need(h);
      p_.setPen(Qt::black);
      p_.setFont(font(8.5, true));
      p_.drawText(QRectF(margin_, y_, width() * 0.23, h), Qt::TextWordWrap, q(r[0]));
      p_.setFont(f);
      p_.drawText(QRectF(margin_ + width() * 0.24, y_, width() * 0.76, h), Qt::TextWordWrap, q(r[1]));
      y_ += h;
    }
    space(4);
  }

 private:
  void start_page() {
    ++page_;
    y_ = margin_;
    p_.setFont(font(7.5));
    p_.setPen(QColor(110, 110, 110));
    const double fy = page_h_ - margin_ / 2;
    p_.drawText(QRectF(margin_, fy - 10, width() * 0.8, 12), Qt::AlignLeft, q(doc_.footer));
    p_.drawText(QRectF(margin_, fy - 10, width(), 12), Qt::AlignRight, QString("page %1").arg(page_));
    p_.setPen(Qt::black);
  }
  QPdfWriter& writer_;
  QPainter& p_;
  const Document& doc_;
  double page_w_ = 210 * mm, page_h_ = 297 * mm, margin_ = 18 * mm;
  double y_ = 0;
  int page_ = 0;
};

std::filesystem::path temp_beside(const std::filesystem::path& path) {
  return path.parent_path() / (path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

}  // namespace

int write_pdf(const std::filesystem::path& path, const Document& doc) {
  ensure_gui();
  // Said before Qt tries (and prints its own "QPainter::begin(): Returned false").
  const auto folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (std::error_code ec; !std::filesystem::is_directory(folder, ec)) {
    throw IoError(fmt::format("{}: cannot write the PDF: the folder {} does not exist", path.string(), folder.string()));
  }
  const auto tmp = temp_beside(path);
  int pages = 0;
  {
    QPdfWriter writer(q(tmp.string()));
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(72);
    writer.setTitle(q(doc.title));
    writer.setCreator("Rampart");
    QPainter painter;
    if (!painter.begin(&writer)) {
      std::filesystem::remove(tmp);
      throw IoError(fmt::format("{}: cannot write the PDF (is the folder writable?)", path.string()));
    }
    painter.setRenderHint(QPainter::Antialiasing);
    PageWriter pw(writer, painter, doc);
    pw.title_block();
    for (const auto& b : doc.blocks) {
      switch (b.kind) {
        case Block::Kind::heading: pw.heading(b.text); break;
        case Block::Kind::paragraph: pw.text(q(b.text), font(9.5)), pw.space(4); break;
        case Block::Kind::formula: pw.formula(b.text, b.note); break;
        case Block::Kind::bullets: pw.bullets(b.items); break;
        case Block::Kind::table:
          if (!b.text.empty()) pw.text(q(b.text), font(9, false, true)), pw.space(2);
          pw.table(b.table);
          break;
        case Block::Kind::plot: pw.plot(b.plot, b.plot_height_mm); break;
      }
    }
    pages = pw.pages();
    painter.end();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw IoError(fmt::format("{}: cannot write: {}", path.string(), ec.message()));
  }
  return pages;
}

void write_plot_png(const std::filesystem::path& path, const Plot& plot, int width_px, int height_px) {
  ensure_gui();
  QImage img(width_px, height_px, QImage::Format_ARGB32);
  // Drawn as a 600-point-wide figure at 72 dpi, then scaled to the pixels asked for.
  img.setDotsPerMeterX(static_cast<int>(std::lround(72 / 0.0254)));
  img.setDotsPerMeterY(static_cast<int>(std::lround(72 / 0.0254)));
  img.fill(Qt::white);
  {
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const double s = width_px / 600.0;
    p.scale(s, s);
    draw_plot(p, QRectF(8, 8, 600 - 16, height_px / s - 16), plot, 9.0);
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!img.save(&buffer, "PNG")) throw IoError(fmt::format("{}: PNG encoding failed", path.string()));
  data::write_file_atomically(path, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

Block heading(std::string text) { return {Block::Kind::heading, std::move(text), {}, {}, {}, {}, 0}; }
Block paragraph(std::string text) { return {Block::Kind::paragraph, std::move(text), {}, {}, {}, {}, 0}; }
Block formula(std::string markup, std::string citation) {
  return {Block::Kind::formula, std::move(markup), std::move(citation), {}, {}, {}, 0};
}
Block bullets(std::vector<std::string> items) { return {Block::Kind::bullets, {}, {}, std::move(items), {}, {}, 0}; }
Block table_block(Table t, std::string caption) { return {Block::Kind::table, std::move(caption), {}, {}, std::move(t), {}, 0}; }
Block plot_block(Plot p, double height_mm) { return {Block::Kind::plot, {}, {}, {}, {}, std::move(p), height_mm}; }

}  // namespace rampart::reports
