// Sections computed in this process, without simulations: Tables 9 and 10 from the published
// polynomials, and the quasi-static single-wheel curves with their multipass optimum.
#include <array>
#include <cstdio>
#include <sstream>

#include "rovercosim/controller/load_optimizer.hpp"
#include "rovercosim/controller/polynomial.hpp"
#include "rovercosim/logger/gnuplot.hpp"
#include "rovercosim/messages/rover.hpp"
#include "rovercosim/runtime/soil_loader.hpp"
#include "rovercosim/terrain/wong_reece_wheel.hpp"
#include "sections.hpp"

namespace rovercosim::study::detail {
namespace {

/// The three F_D(F_n) polynomials of eq. 14 or eq. 16: front pass 1, middle pass 2, rear pass 3.
std::vector<std::vector<double>> publishedCurves(const nlohmann::json& poly) {
  std::vector<std::vector<double>> curves;
  for (const char* k : {"front_pass1", "middle_pass2", "rear_pass3"}) curves.push_back(poly.at(k).get<std::vector<double>>());
  return curves;
}

/// "[-2.50e-04, 0.215, 1.73]"
std::string coefficientsText(const std::vector<double>& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.2e, %.3g, %.3g]", c[0], c[1], c[2]);
  return buf;
}

struct Curve {
  std::string label;
  std::vector<double> fd;   ///< drawbar pull at each load [N]
  std::vector<double> fit;  ///< quadratic, highest power first
};

}  // namespace

Section tables9and10(const Inputs& in) {
  Section s;
  const double total_load = in.paper.at("rover_rcp").at("total_load_N_eq15").get<double>();
  std::ostringstream md;
  md << "\n## Tables 9 and 10: optimal load distribution from the published F_D(F_n) polynomials\n\n"
        "Solved with `controller::optimizeLoad` (eq. 13, NLopt SLSQP), w_t = " << fmt(total_load) << " N, two wheels per "
        "curve. Tolerance: 2 N per wheel (the published coefficients are rounded).\n\n"
        "| table | wheel | study F_n (N) | ours F_n (N) | difference (N) |\n| --- | --- | --- | --- | --- |\n";
  const struct { const char* table; const char* poly; const char* id; } sets[] = {
      {"table9_optimum_soilB_slip50", "eq14_soilB_slip50_polynomials", "table9"},
      {"table10_optimum_soilA_slip60", "eq16_soilA_slip60_polynomials", "table10"}};
  for (const auto& set : sets) {
    const auto& tab = in.paper.at(set.table);
    controller::LoadOptimizerParams p;
    p.drawbar_pull_curves = publishedCurves(in.paper.at(set.poly));
    p.total_load_N = total_load;
    p.wheels_per_curve = 2;
    const controller::LoadOptimum r = controller::optimizeLoad(p);
    const char* wheels[] = {"front", "middle", "rear"};
    for (int i = 0; i < 3; ++i) {
      const double study = tab.at(std::string(wheels[i]) + "_N").get<double>();
      s.checks.push_back(checkAbs(std::string(set.id) + "." + wheels[i], set.id, std::string(wheels[i]) + " wheel F_n (N)",
                                  study, r.normal_forces_N[i], 2.0, "±2 N"));
      md << "| " << set.id << " | " << wheels[i] << "_N | " << fmt(study) << " | " << fmt(r.normal_forces_N[i]) << " | "
         << signedFmt(r.normal_forces_N[i] - study) << " |\n";
    }
    const double eta = tab.at("nfd_N").get<double>();
    md << "| " << set.id << " | eta (sample form, info) | " << fmt(eta) << " | " << fmt(r.nfd_sample_N) << " | "
       << signedFmt(r.nfd_sample_N - eta) << " |\n";
    s.data[set.id] = {{"normal_forces_N", r.normal_forces_N}, {"nfd_N", r.nfd_N}, {"nfd_sample_N", r.nfd_sample_N},
                      {"total_drawbar_pull_N", r.total_drawbar_pull_N}};
  }
  s.markdown = md.str();
  return s;
}

namespace {

/// The curves of the section: soils A and B at several slips, passes 1-3 on soil B at 50 % and
/// soil A at 60 % (the study's eq. 14 / eq. 16 settings).
struct CurveSet {
  std::vector<double> loads;
  std::vector<Curve> curves;
  std::map<std::string, std::size_t> pass1;  ///< "A0.5" -> index
  std::array<std::size_t, 3> b50{}, a60{};   ///< passes 1-3
};

CurveSet computeCurves(const terrain::WheelParams& wheel, const terrain::ContactModelParams& model,
                       const terrain::MultipassParams& mp) {
  CurveSet c;
  for (double w = 100.0; w <= 600.0 + 1e-9; w += 25.0) c.loads.push_back(w);
  const auto curve = [&](const std::string& soil_name, double slip, int pass) {
    Curve cv;
    cv.label = "soil " + soil_name + ", s = " + fmt(slip, 2) + ", pass " + std::to_string(pass);
    const auto rows = terrain::quasiStaticCurve(runtime::loadSoil(soil_name), mp, pass - 1, wheel, model, slip, c.loads);
    for (const auto& q : rows) cv.fd.push_back(q.drawbar_pull_N);
    cv.fit = controller::fitPolynomial(c.loads, cv.fd, 2);
    c.curves.push_back(cv);
    return c.curves.size() - 1;
  };
  for (const char* soil : {"A", "B"}) {
    for (double slip : {0.2, 0.5, 0.6}) c.pass1[std::string(soil) + fmt(slip, 1)] = curve(soil, slip, 1);
  }
  for (int p = 1; p <= 3; ++p) {
    c.b50[p - 1] = p == 1 ? c.pass1["B0.5"] : curve("B", 0.5, p);
    c.a60[p - 1] = p == 1 ? c.pass1["A0.6"] : curve("A", 0.6, p);
  }
  return c;
}

/// Passes 2 and 3 above pass 1, Table 8 soil, sub-linearity: the section's relations.
void curveChecks(const Inputs& in, const CurveSet& c, const terrain::WheelParams& wheel,
                 const terrain::ContactModelParams& model, const terrain::MultipassParams& mp, Section& s) {
  const auto above = [&](std::size_t hi, std::size_t lo) {
    double worst = 1e300;
    for (std::size_t i = 0; i < c.loads.size(); ++i) worst = std::min(worst, c.curves[hi].fd[i] - c.curves[lo].fd[i]);
    return worst;
  };
  for (const auto& [label, set] : {std::pair{"soilB.slip50", c.b50}, std::pair{"soilA.slip60", c.a60}}) {
    for (int p : {2, 3}) {
      const double m = above(set[p - 1], set[0]);
      s.checks.push_back(checkRelation("single_wheel." + std::string(label) + ".pass" + std::to_string(p) + "_above_pass1",
                                       "single wheel",
                                       "pass " + std::to_string(p) + " F_D above pass 1 at every load 100–600 N (" + label + ")",
                                       "pass " + std::to_string(p) + " > pass 1", "min margin " + signedFmt(m) + " N", m > 0.0));
    }
  }
  // Table 8 soil at its vertical load: passes 1-3 at 50 % slip.
  const double load = in.paper.at("multipass").at("table8_soil").at("vertical_load_N").get<double>();
  std::array<double, 3> fd{};
  for (int p = 1; p <= 3; ++p) {
    fd[p - 1] = terrain::quasiStaticCurve(runtime::loadSoil("table8"), mp, p - 1, wheel, model, 0.5, {load})[0].drawbar_pull_N;
  }
  for (int p : {2, 3}) {
    s.checks.push_back(checkRelation("single_wheel.table8.pass" + std::to_string(p) + "_above_pass1", "single wheel",
                                     "Table 8 soil, " + fmt(load, 0) + " N, 50 % slip: pass " + std::to_string(p) +
                                         " F_D above pass 1",
                                     "pass " + std::to_string(p) + " > pass 1", fmt(fd[p - 1]) + " N vs " + fmt(fd[0]) + " N",
                                     fd[p - 1] > fd[0]));
  }
  s.data["table8_500N_slip50_fd_N"] = fd;
  // Sub-linearity: F_D/F_n at 600 N relative to F_D/F_n at 100 N (1 = linear; smaller = more sub-linear).
  for (double slip : {0.5, 0.6}) {
    const auto ratio = [&](std::size_t i) {
      return (c.curves[i].fd.back() / c.loads.back()) / (c.curves[i].fd.front() / c.loads.front());
    };
    const double ra = ratio(c.pass1.at("A" + fmt(slip, 1))), rb = ratio(c.pass1.at("B" + fmt(slip, 1)));
    s.checks.push_back(checkRelation("single_wheel.sublinear_B_vs_A.slip" + fmt(100 * slip, 0), "single wheel",
                                     "soil B more sub-linear than A at s = " + fmt(slip, 1) +
                                         " ((F_D/F_n at 600 N) / (F_D/F_n at 100 N))",
                                     "B < A", "B " + fmt(rb, 3) + ", A " + fmt(ra, 3), rb < ra));
  }
}

/// Our own multipass optimum against the uniform distribution (informational).
std::string optimumTable(const Inputs& in, const CurveSet& c) {
  std::ostringstream md;
  md << "\n### Multipass optimum vs uniform distribution (our fitted curves)\n\n"
        "| case | optimal F_n front / middle / rear (N) | total F_D optimal (N) | total F_D uniform (N) | gain |\n"
        "| --- | --- | --- | --- | --- |\n";
  for (const auto& [label, set] : {std::pair{"soil B, 50 %", c.b50}, std::pair{"soil A, 60 %", c.a60}}) {
    controller::LoadOptimizerParams p;
    for (std::size_t i : set) p.drawbar_pull_curves.push_back(c.curves[i].fit);
    p.total_load_N = in.paper.at("rover_rcp").at("total_load_N_eq15").get<double>();
    const controller::LoadOptimum r = controller::optimizeLoad(p);
    double uniform = 0.0;
    for (const auto& cv : p.drawbar_pull_curves) uniform += 2.0 * controller::evalPolynomial(cv, p.total_load_N / kWheelCount);
    md << "| " << label << " | " << fmt(r.normal_forces_N[0]) << " / " << fmt(r.normal_forces_N[1]) << " / "
       << fmt(r.normal_forces_N[2]) << " | " << fmt(r.total_drawbar_pull_N) << " | " << fmt(uniform) << " | "
       << signedFmt(100.0 * (r.total_drawbar_pull_N / uniform - 1.0)) << " % |\n";
  }
  return md.str();
}

}  // namespace

Section singleWheelCurves(const Inputs& in) {
  Section s;
  const terrain::WheelParams wheel{in.paper.at("wheel").at("radius_m").get<double>(),
                                   in.paper.at("wheel").at("width_m").get<double>()};
  const terrain::ContactModelParams model;  // c1, c2, theta_m slip limit defaults (idl/scenario.proto)
  const terrain::MultipassParams mp;
  const CurveSet c = computeCurves(wheel, model, mp);
  std::ostringstream md;
  md << "\n## Single-wheel F_D vs F_n curves (quasi-static, `terrain::solveQuasiStatic`)\n\n"
        "Wheel r = " << fmt(wheel.radius_m, 3) << " m, b = " << fmt(wheel.width_m, 2) << " m, c1 = " << fmt(model.c1, 2)
     << ", c2 = " << fmt(model.c2, 2) << ", θm slip limit " << fmt(model.theta_m_slip_limit, 2)
     << ". Pass i sees the soil after i - 1 passes at the same slip (eqs. 10–12, Table 7; k_c and k_φ scale with c and "
        "the density).\n"
     << "\n| curve | F_D at 100 N | F_D at 300 N | F_D at 600 N | fit a (1/N) | fit b | fit c (N) |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& cv : c.curves) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3e", cv.fit[0]);
    md << "| " << cv.label << " | " << fmt(cv.fd.front()) << " | " << fmt(cv.fd[8]) << " | " << fmt(cv.fd.back()) << " | "
       << buf << " | " << fmt(cv.fit[1], 3) << " | " << fmt(cv.fit[2], 2) << " |\n";
  }
  const auto e14 = publishedCurves(in.paper.at("eq14_soilB_slip50_polynomials"));
  const auto e16 = publishedCurves(in.paper.at("eq16_soilA_slip60_polynomials"));
  md << "\nStudy eq. 14 (soil B, 50 %): front pass 1 " << coefficientsText(e14[0]) << ", middle pass 2 "
     << coefficientsText(e14[1]) << ", rear pass 3 " << coefficientsText(e14[2]) << ". Eq. 16 (soil A, 60 %): "
     << coefficientsText(e16[0]) << ", " << coefficientsText(e16[1]) << ", " << coefficientsText(e16[2]) << ".\n";
  curveChecks(in, c, wheel, model, mp, s);
  md << optimumTable(in, c);
  PlotSpec plot{"fd_vs_fn", {}, ""};
  const std::string dat = in.plots_dir + "/fd_vs_fn.dat";
  std::ostringstream data, gp;
  gp << "set xlabel 'F_n (N)'\nset ylabel 'F_D (N)'\nset key left top\nset title 'Single-wheel drawbar pull vs normal load'\nplot ";
  for (std::size_t i = 0; i < c.curves.size(); ++i) {
    data << "# " << c.curves[i].label << "\n";
    for (std::size_t k = 0; k < c.loads.size(); ++k) data << c.loads[k] << ' ' << c.curves[i].fd[k] << '\n';
    data << "\n\n";
    gp << (i ? ", " : "") << "'" << dat << "' index " << i << " with lines lw 2 " << logger::gnuplotLineStyle(i)
       << " title '" << c.curves[i].label << "'";
  }
  gp << '\n';
  plot.data_files[dat] = data.str();
  plot.script = gp.str();
  s.plots.push_back(plot);
  md << plotImage("fd_vs_fn");
  s.markdown = md.str();
  return s;
}

}  // namespace rovercosim::study::detail
