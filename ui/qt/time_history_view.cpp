#include "ui/qt/time_history_view.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/common/conventions.hpp"

namespace helmwave::gui {

std::vector<double> niceTicks(double low, double high, int target) {
  std::vector<double> ticks;
  if (!(high > low) || target < 1)
    return ticks;
  const double raw = (high - low) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    step = factor * magnitude;
    if (step >= raw)
      break;
  }
  for (double tick = std::ceil(low / step) * step; tick <= high + 1e-9 * step; tick += step)
    ticks.push_back(std::abs(tick) < 1e-12 * step ? 0.0 : tick);
  return ticks;
}

namespace {

struct Channel {
  QString title;
  QColor color;
  std::function<double(const maneuvering::ManeuverTimeSeries&, std::size_t)> value;
};

QString tickLabel(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  return QString::number(value, 'f', std::min(decimals, 4));
}

void drawChannel(QPainter& painter, const QRectF& frame, const Channel& channel,
                 const maneuvering::ManeuverTimeSeries& series, double tMax, double cursorTime) {
  const QFontMetrics metrics = painter.fontMetrics();
  const QRectF plot = frame.adjusted(52, 22, -10, -22);
  painter.setPen(QColor(40, 40, 40));
  QFont titleFont = painter.font();
  titleFont.setBold(true);
  painter.save();
  painter.setFont(titleFont);
  painter.drawText(QRectF(plot.left(), frame.top() + 2, plot.width(), 18), Qt::AlignLeft | Qt::AlignVCenter,
                   channel.title);
  painter.restore();
  painter.fillRect(plot, Qt::white);

  const std::size_t n = series.size();
  double low = 0.0, high = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double value = channel.value(series, i);
    if (!std::isfinite(value))
      continue;
    low = std::min(low, value);
    high = std::max(high, value);
  }
  if (high - low < 1e-9) {
    high += 1.0;
    low -= 1.0;
  }
  const double margin = 0.05 * (high - low);
  low -= margin;
  high += margin;
  auto mapX = [&](double t) { return plot.left() + plot.width() * t / tMax; };
  auto mapY = [&](double v) { return plot.bottom() - plot.height() * (v - low) / (high - low); };

  // Grid and tick labels.
  painter.setPen(QPen(QColor(225, 225, 225), 1));
  const auto yTicks = niceTicks(low, high, 4);
  const auto tTicks = niceTicks(0.0, tMax, 6);
  const double yStep = yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0;
  const double tStep = tTicks.size() > 1 ? tTicks[1] - tTicks[0] : 1.0;
  for (double tick : yTicks)
    painter.drawLine(QPointF(plot.left(), mapY(tick)), QPointF(plot.right(), mapY(tick)));
  for (double tick : tTicks)
    painter.drawLine(QPointF(mapX(tick), plot.top()), QPointF(mapX(tick), plot.bottom()));
  painter.setPen(QColor(90, 90, 90));
  for (double tick : yTicks)
    painter.drawText(QRectF(frame.left(), mapY(tick) - 8, 48, 16), Qt::AlignRight | Qt::AlignVCenter,
                     tickLabel(tick, yStep));
  // Time tick labels, leaving room for the axis title at the right end.
  const QString timeTitle = QStringLiteral("t [s]");
  const double titleWidth = metrics.horizontalAdvance(timeTitle) + 6.0;
  for (double tick : tTicks) {
    const QString label = tickLabel(tick, tStep);
    if (mapX(tick) + metrics.horizontalAdvance(label) / 2.0 > plot.right() - titleWidth)
      continue;
    painter.drawText(QRectF(mapX(tick) - 30, plot.bottom() + 2, 60, 16), Qt::AlignHCenter | Qt::AlignTop,
                     label);
  }
  painter.drawText(QRectF(plot.right() - titleWidth, plot.bottom() + 2, titleWidth, 16),
                   Qt::AlignRight | Qt::AlignTop, timeTitle);
  if (low < 0.0 && high > 0.0) {
    painter.setPen(QPen(QColor(160, 160, 160), 1));
    painter.drawLine(QPointF(plot.left(), mapY(0.0)), QPointF(plot.right(), mapY(0.0)));
  }
  painter.setPen(QPen(QColor(150, 150, 150), 1));
  painter.drawRect(plot);

  // The curve, decimated to the minimum and maximum per pixel column (a run may have 10^5 samples; the
  // picture is the same and the paint stays a few milliseconds).
  QPainterPath path;
  bool started = false;
  auto addPoint = [&](double x, double y) {
    if (started) {
      path.lineTo(QPointF(x, y));
    } else {
      path.moveTo(QPointF(x, y));
      started = true;
    }
  };
  int column = std::numeric_limits<int>::min();
  double columnMin = 0.0, columnMax = 0.0, columnX = 0.0;
  auto flush = [&] {
    if (column == std::numeric_limits<int>::min())
      return;
    addPoint(columnX, mapY(columnMin));
    if (columnMax != columnMin)
      addPoint(columnX, mapY(columnMax));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double value = channel.value(series, i);
    if (!std::isfinite(value))
      continue;
    const double x = mapX(series.time[i]);
    const int pixel = static_cast<int>(std::floor(x));
    if (pixel != column) {
      flush();
      column = pixel;
      columnX = x;
      columnMin = columnMax = value;
    } else {
      columnMin = std::min(columnMin, value);
      columnMax = std::max(columnMax, value);
    }
  }
  flush();
  painter.save();
  painter.setClipRect(plot);
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setPen(QPen(channel.color, 1.6));
  painter.drawPath(path);
  if (cursorTime >= 0.0 && cursorTime <= tMax) {
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setPen(QPen(QColor(200, 60, 40), 1, Qt::DashLine));
    painter.drawLine(QPointF(mapX(cursorTime), plot.top()), QPointF(mapX(cursorTime), plot.bottom()));
  }
  painter.restore();
}

}  // namespace

TimeHistoryView::TimeHistoryView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumHeight(220);
}

void TimeHistoryView::setResult(SharedManeuverResult result) {
  result_ = std::move(result);
  update();
}

void TimeHistoryView::setCursorTime(double time) {
  cursorTime_ = time;
  update();
}

void TimeHistoryView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(246, 247, 249));
  if (!result_ || result_->series.size() < 2) {
    painter.setPen(QColor(120, 120, 120));
    painter.drawText(rect(), Qt::AlignCenter, tr("Time histories appear here while a run computes."));
    return;
  }
  const auto& series = result_->series;
  const double psi0 = series.psi.front();
  std::vector<Channel> channels = {
      {tr("Heading change psi - psi0 [deg]"), QColor(31, 119, 180),
       [psi0](const auto& s, std::size_t i) { return radiansToDegrees(s.psi[i] - psi0); }},
      {tr("Rudder angle delta [deg] (+ = starboard)"), QColor(214, 39, 40),
       [](const auto& s, std::size_t i) {
         return i < s.rudderAngle.size() ? radiansToDegrees(s.rudderAngle[i]) : NAN;
       }},
      {tr("Surge speed u [m/s]"), QColor(44, 160, 44),
       [](const auto& s, std::size_t i) { return i < s.u.size() ? s.u[i] : NAN; }},
      {tr("Yaw rate r [deg/s] (+ = to port)"), QColor(148, 103, 189),
       [](const auto& s, std::size_t i) { return i < s.r.size() ? radiansToDegrees(s.r[i]) : NAN; }},
  };
  auto nonZero = [](const std::vector<double>& values) {
    return std::any_of(values.begin(), values.end(), [](double v) { return v != 0.0; });
  };
  if (nonZero(series.waveSurgeForce) || nonZero(series.waveSwayForce) || nonZero(series.waveYawMoment)) {
    channels.push_back(
        {tr("Mean wave surge force X_W [kN]"), QColor(255, 127, 14), [](const auto& s, std::size_t i) {
           return i < s.waveSurgeForce.size() ? s.waveSurgeForce[i] / 1e3 : NAN;
         }});
    channels.push_back(
        {tr("Mean wave sway force Y_W [kN]"), QColor(140, 86, 75), [](const auto& s, std::size_t i) {
           return i < s.waveSwayForce.size() ? s.waveSwayForce[i] / 1e3 : NAN;
         }});
    channels.push_back({tr("Mean wave yaw moment N_W [MN m] (+ = to port)"), QColor(23, 190, 207),
                        [](const auto& s, std::size_t i) {
                          return i < s.waveYawMoment.size() ? s.waveYawMoment[i] / 1e6 : NAN;
                        }});
  }
  const int columns = 2;
  const int rows = static_cast<int>((channels.size() + 1) / 2);
  const double tMax = std::max(series.time.back(), 1e-6);
  const double cellWidth = static_cast<double>(width()) / columns;
  const double cellHeight = static_cast<double>(height()) / rows;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const int column = static_cast<int>(c) % columns;
    const int row = static_cast<int>(c) / columns;
    drawChannel(painter, QRectF(column * cellWidth, row * cellHeight, cellWidth, cellHeight), channels[c],
                series, tMax, cursorTime_);
  }
}

}  // namespace helmwave::gui
