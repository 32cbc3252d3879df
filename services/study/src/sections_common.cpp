// The run table of the study and the helpers its sections share.
#include <cstdio>

#include "sections.hpp"

namespace rovercosim::study::detail {

const std::vector<StudyRun>& studyRuns() {
  static const std::vector<StudyRun> runs = [] {
    std::vector<StudyRun> r;
    const auto run = [&](const std::string& name, bool quick, bool csv = false) {
      r.push_back({name, name, JobKind::kRun, quick, csv, nlohmann::json::object(), ""});
    };
    // Table 3: the three Table 2 slopes at T = 0, 20, 50 N m (case 2 in the reduced set).
    for (int cs : {1, 2, 3}) {
      for (int t : {0, 20, 50}) run("table3-case" + std::to_string(cs) + "-T" + std::to_string(t), cs == 2);
    }
    // Section 6: drawbar-pull tests.
    for (const char* s : {"rear", "front", "front-9Nm"}) run(std::string("section6-") + s, true);
    for (const char* s : {"front-25Nm", "front-32Nm"}) run(std::string("section6-") + s, false);
    // Fig. 9: eta at 10 deg, and the largest slope climbed.
    for (const char* s : {"fig9-default", "fig9-com-forward-60Nm"}) {
      run(s, true);
      r.push_back({std::string(s) + "-max-slope", s, JobKind::kMaxSlope, false, false, nlohmann::json::object(), ""});
    }
    // Time histories (section 5, section 6.2) and the runs reported as numbers only.
    run("section5-torque-step", false, true);
    run("section6-online-16-32", false, true);
    // Section 3: the 22.5 kg payload slid along the body (x = 0 is fig9-default).
    for (double x : {-0.4, -0.2, 0.2, 0.4, 0.6}) {
      r.push_back({"payload-sweep-x" + fmt(x, 1), "payload-sweep-10deg", JobKind::kRun, false, false,
                   {{"rover.payload_position_m", x}}, ""});
    }
    for (const char* n : {"table6-slope1", "table6-slope2", "table6-slope3", "payload-22.5kg-soilB-7.5deg",
                          "payload-45kg-soilB-7.5deg", "multipass-passive-soilA-slip60", "multipass-optimal-soilA-slip60",
                          "multipass-passive-soilB-slip50", "multipass-optimal-soilB-slip50"}) {
      run(n, false);
    }
    addSoilModelRuns(r);
    return r;
  }();
  return runs;
}

const RunResult& Inputs::run(const std::string& name) const {
  static const RunResult none;
  const auto it = results.find(name);
  return it == results.end() ? none : it->second;
}

double Inputs::num(const std::string& name, const char* key) const {
  const RunResult& r = run(name);
  if (!r.ok || !r.summary.contains(key) || !r.summary[key].is_number()) return NAN;
  return r.summary[key].get<double>();
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string signedFmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", digits, v);
  return buf;
}

StudyCheck checkAbs(const std::string& id, const std::string& study, const std::string& what, double study_value,
                    double ours, double tol, const std::string& tol_text, int digits) {
  const double d = ours - study_value;
  return {id, study, what, fmt(study_value, digits), fmt(ours, digits), signedFmt(d, digits), tol_text,
          std::isfinite(d) && std::fabs(d) <= tol};
}

StudyCheck checkRel(const std::string& id, const std::string& study, const std::string& what, double study_value,
                    double ours, double rel, double abs_floor, const std::string& tol_text, int digits) {
  return checkAbs(id, study, what, study_value, ours, std::max(rel * std::fabs(study_value), abs_floor), tol_text, digits);
}

StudyCheck checkRelation(const std::string& id, const std::string& study, const std::string& what,
                         const std::string& study_text, const std::string& ours_text, bool pass) {
  return {id, study, what, study_text, ours_text, "-", "relation holds", pass};
}

std::string plotImage(const std::string& name) { return "\n![" + name + "](plots/" + name + ".png)\n"; }

}  // namespace rovercosim::study::detail
