#include "rovercosim/terrain/table_model.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rovercosim/terrain/rolling_contact.hpp"

namespace rovercosim::terrain {
namespace {

[[noreturn]] void fail(const std::string& source, std::size_t line, std::size_t column, const std::string& what) {
  throw std::invalid_argument(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

/// Cells of one CSV line with the column (1-based) each starts at.
std::vector<std::pair<std::string, std::size_t>> cells(std::string_view line) {
  std::vector<std::pair<std::string, std::size_t>> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      out.push_back({trim(line.substr(start, i - start)), start + 1});
      start = i + 1;
    }
  }
  return out;
}

/// Linear interpolation along growing x; below x[0] from (0, 0), above the end the last segment.
double along(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front() * std::max(at, 0.0) / x.front();
  std::size_t k = 1;
  while (k + 1 < x.size() && at > x[k]) ++k;
  const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

}  // namespace

std::vector<WheelTableRow> parseWheelTable(std::string_view text, const std::string& source) {
  std::vector<WheelTableRow> rows;
  std::map<std::string, std::size_t> column;  // name -> cell index
  std::vector<std::size_t> row_lines;
  std::size_t line_no = 0;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto cs = cells(line);
    if (column.empty()) {  // the header
      for (std::size_t i = 0; i < cs.size(); ++i) column[cs[i].first] = i;
      for (const char* name : kWheelTableColumns) {
        if (!column.count(name)) fail(source, line_no, 1, std::string("missing column \"") + name + "\" in the header");
      }
      continue;
    }
    const auto value = [&](const char* name) {
      const std::size_t i = column.at(name);
      if (i >= cs.size()) fail(source, line_no, line.size() + 1, std::string("no value for column \"") + name + "\"");
      const std::string& cell = cs[i].first;
      double v = 0.0;
      const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || res.ec != std::errc() || res.ptr != cell.data() + cell.size() || !std::isfinite(v)) {
        fail(source, line_no, cs[i].second, std::string(name) + " = \"" + cell + "\" is not a finite number");
      }
      return std::pair{v, cs[i].second};
    };
    WheelTableRow r;
    r.slip = value("slip").first;
    const auto [load, load_col] = value("load_N");
    const auto [pass, pass_col] = value("pass");
    const auto [sinkage, sink_col] = value("sinkage_m");
    r.drawbar_pull_N = value("drawbar_pull_N").first;
    r.driving_torque_Nm = value("driving_torque_Nm").first;
    if (!(r.slip >= -1.0 && r.slip <= 1.0)) fail(source, line_no, value("slip").second, "slip outside [-1, 1]");
    if (!(load > 0.0)) fail(source, line_no, load_col, "load_N must be > 0");
    if (!(sinkage > 0.0)) fail(source, line_no, sink_col, "sinkage_m must be > 0");
    if (!(pass >= 1.0 && pass == std::floor(pass) && pass <= 1000)) fail(source, line_no, pass_col, "pass must be an integer in [1, 1000]");
    r.load_N = load;
    r.sinkage_m = sinkage;
    r.pass = static_cast<int>(pass);
    rows.push_back(r);
    row_lines.push_back(line_no);
  }
  if (column.empty()) fail(source, line_no + 1, 1, "no header line (slip,load_N,pass,sinkage_m,drawbar_pull_N,driving_torque_Nm)");
  // Every pass needs 2 slips, every (pass, slip) 2 loads with sinkage growing with load.
  std::map<int, std::map<double, std::vector<std::size_t>>> groups;
  for (std::size_t i = 0; i < rows.size(); ++i) groups[rows[i].pass][rows[i].slip].push_back(i);
  if (groups.empty()) fail(source, line_no, 1, "too few rows: the table holds none");
  for (auto& [pass, by_slip] : groups) {
    if (by_slip.size() < 2) {
      fail(source, row_lines[by_slip.begin()->second.front()], 1,
           "too few rows: pass " + std::to_string(pass) + " has " + std::to_string(by_slip.size()) +
               " slip, at least 2 are needed");
    }
    for (auto& [slip, idx] : by_slip) {
      std::ostringstream what;
      what << "pass " << pass << ", slip " << slip;
      if (idx.size() < 2) fail(source, row_lines[idx.front()], 1, "too few rows: " + what.str() + " has 1 load, at least 2 are needed");
      std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return rows[a].load_N < rows[b].load_N; });
      for (std::size_t k = 1; k < idx.size(); ++k) {
        if (!(rows[idx[k]].sinkage_m > rows[idx[k - 1]].sinkage_m) || rows[idx[k]].load_N == rows[idx[k - 1]].load_N) {
          fail(source, row_lines[idx[k]], 1,
               "non-monotone sinkage in load: " + what.str() + ": the sinkage must grow with the load");
        }
      }
    }
  }
  return rows;
}

std::string writeWheelTable(const std::vector<WheelTableRow>& rows, const std::vector<std::string>& comment) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& c : comment) out << "# " << c << '\n';
  for (std::size_t i = 0; i < std::size(kWheelTableColumns); ++i) out << (i ? "," : "") << kWheelTableColumns[i];
  out << '\n';
  for (const auto& r : rows) {
    out << r.slip << ',' << r.load_N << ',' << r.pass << ',' << r.sinkage_m << ',' << r.drawbar_pull_N << ','
        << r.driving_torque_Nm << '\n';
  }
  return out.str();
}

void TableModelParams::validate() const {
  if (rows.empty()) throw std::invalid_argument("terrain.table: the table holds no rows");
  if (!(lateral_friction > 0.0 && lateral_friction <= 2.0)) {
    std::ostringstream msg;
    msg << "terrain.table.lateral_friction = " << lateral_friction << " is outside the allowed range (0, 2]";
    throw std::invalid_argument(msg.str());
  }
}

TableModel::TableModel(const TableModelParams& table, const TerrainParams& terrain)
    : lateral_friction_(table.lateral_friction), terrain_(terrain), state_(terrain.cell_size_m) {
  table.validate();
  terrain_.validate();
  std::map<int, std::map<double, std::vector<const WheelTableRow*>>> groups;
  for (const auto& r : table.rows) groups[r.pass][r.slip].push_back(&r);
  for (const auto& [pass, by_slip] : groups) {
    PassCurves pc;
    pc.pass = pass;
    for (const auto& [slip, rows] : by_slip) {
      std::vector<const WheelTableRow*> sorted = rows;
      std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->sinkage_m < b->sinkage_m; });
      Curve c;
      c.slip = slip;
      for (const auto* r : sorted) {
        c.sinkage.push_back(r->sinkage_m);
        c.normal.push_back(r->load_N);
        c.drawbar.push_back(r->drawbar_pull_N);
        c.torque.push_back(r->driving_torque_Nm);
      }
      pc.curves.push_back(std::move(c));
    }
    passes_.push_back(std::move(pc));
  }
}

const TableModel::PassCurves& TableModel::passCurves(int pass) const {
  for (const auto& p : passes_) {
    if (p.pass >= pass) return p;  // the measured pass at or above; the last one past the end
  }
  return passes_.back();
}

TableModel::Point TableModel::evaluate(int pass, double slip, double sinkage_m) const {
  const auto& curves = passCurves(pass).curves;
  std::size_t b = 1;
  while (b + 1 < curves.size() && slip > curves[b].slip) ++b;
  const Curve& lo = curves[b - 1];
  const Curve& hi = curves[b];
  const double span = hi.slip - lo.slip;
  const double t = std::clamp((slip - lo.slip) / span, 0.0, 1.0);
  const bool inside = slip > lo.slip && slip < hi.slip;
  Point p;
  const auto mix = [&](const std::vector<double> Curve::*y, double& value, double& slope) {
    const double a = along(lo.sinkage, lo.*y, sinkage_m), c = along(hi.sinkage, hi.*y, sinkage_m);
    value = a + t * (c - a);
    slope = inside ? (c - a) / span : 0.0;
  };
  mix(&Curve::normal, p.normal_N, p.d_normal_d_slip);
  mix(&Curve::drawbar, p.drawbar_pull_N, p.d_drawbar_d_slip);
  mix(&Curve::torque, p.torque_Nm, p.d_torque_d_slip);
  return p;
}

void TableModel::step(const WheelInputs& in, WheelOutputs& out) {
  const double r = terrain_.wheel.radius_m;
  const double beta0 = 0.1;  // lateral slip at which the lateral law reaches tanh(1) of its limit
  for (int i = 0; i < kWheelCount; ++i) {
    const WheelState& w = in[i];
    WheelTrack& track = state_.tracks[i];
    followWheel(state_, track, w.position_x_m, w.position_y_m, terrain_.multipass_enabled);
    const RollingContact rc = rollingContact(w, r, terrain_.slip_velocity_floor_m_s);
    WheelContact& o = out[i];
    o = WheelContact{};
    o.sinkage_m = w.sinkage_m;
    o.slip = rc.slip.slip;
    o.passes = track.passes_seen;
    if (w.sinkage_m > 0.0) {
      const Point p = evaluate(track.passes_seen + 1, rc.slip.slip, w.sinkage_m);
      // Below the slip floor the wheel neither shears nor compacts the soil (wong_reece_wheel.hpp).
      const double fade = rc.shear_factor;
      const double damping = terrain_.contact.sinkage_damping_Ns_m;
      o.force_normal_N = std::max(0.0, p.normal_N + damping * w.sinkage_rate_m_s);
      o.force_lon_N = rc.dir * fade * p.drawbar_pull_N;
      o.resisting_torque_Nm = rc.dir * fade * p.torque_Nm;
      const double th = std::tanh(rc.beta / beta0);
      o.force_lat_N = -lateral_friction_ * o.force_normal_N * th;
      auto& J = o.jacobian;
      const auto& s = rc.slip;
      J[0] = fade * p.d_drawbar_d_slip * s.d_slip_d_v;
      J[2] = fade * p.d_drawbar_d_slip * s.d_slip_d_omega;
      const double d_lat_d_beta = -lateral_friction_ * o.force_normal_N * (1.0 - th * th) / beta0;
      const double d_beta_d_ref = -rc.beta / s.reference_speed_m_s;
      J[4] = d_lat_d_beta * d_beta_d_ref * s.d_reference_d_v;
      J[5] = d_lat_d_beta / s.reference_speed_m_s;
      J[6] = d_lat_d_beta * d_beta_d_ref * s.d_reference_d_omega;
      if (o.force_normal_N > 0.0) {
        J[8] = p.d_normal_d_slip * s.d_slip_d_v;
        J[10] = p.d_normal_d_slip * s.d_slip_d_omega;
        J[11] = damping;
      }
      J[12] = fade * p.d_torque_d_slip * s.d_slip_d_v;
      J[14] = fade * p.d_torque_d_slip * s.d_slip_d_omega;
      if (rc.backward) {  // the mirror, as in the Wong–Reece model
        J[4] = -J[4];
        J[6] = -J[6];
        J[8] = -J[8];
        J[10] = -J[10];
      }
    }
    recordContact(track, rc.slip.slip, w.sinkage_m);
  }
}

}  // namespace rovercosim::terrain
