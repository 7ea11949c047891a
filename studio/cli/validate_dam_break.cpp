// `flotsam validate dam-break-front`: cases/dam-break.toml (H = 2L, L = 1 m)
// at dx 0.02, its surge front Z = x/L (measure/surge_front.hpp) against
// T = t sqrt(2g/L) up to T = 3, as tests/validation/dam_break_test.cpp
// measures it. Asserted (issue 17): the front within 10% of Martin & Moyce
// 1952 with the experiment's clock started late by Lethe's fixed dT = 0.175
// (measure/front_error.hpp, kMartinMoyceClockShift; not fitted), and the
// run-out speed dZ/dT over T in [1.602, 2.950] within 10% of theirs.
// Reported: the unshifted largest errors against Martin & Moyce and
// Koshizuka & Oka 1996.
#include <algorithm>
#include <cmath>

#include "measure/front_error.hpp"
#include "measure/surge_front.hpp"
#include "validation_case.hpp"

namespace flotsam::cli {

CaseResult validate_dam_break_front(const ValidationCase& vc, const ValidationContext& ctx) {
  const auto mm = reference_curve(ctx, "martin_moyce_1952_n2_a1.125in.txt");
  const auto ko = reference_curve(ctx, "koshizuka_oka_1996_front.txt");
  const Scene scene = validation_scene(vc, ctx);
  Compiled c = compile(scene);
  const double g = std::abs(c.model.gravity[1]);
  const double L = scene.water.empty() ? 1.0 : scene.water.front().max[0] - scene.water.front().min[0];
  const double T_of_t = std::sqrt(2.0 * g / L);
  // The front every 0.05 in T up to 3, and at the run-out speed's two times
  std::vector<double> T;
  for (int k = 1; k <= 60; ++k) T.push_back(0.05 * k);
  T.push_back(1.602);
  T.push_back(2.950);
  std::sort(T.begin(), T.end());
  std::vector<double> t;
  for (const double v : T) t.push_back(v / T_of_t);
  FrontCurve front;
  run_to_times(c, t, [&](double time, const Snapshot& s) { front.emplace_back(time * T_of_t, surge_front(s, c.model.spacing) / L); });

  CaseResult out;
  const FrontError shifted = front_error(front, mm, kMartinMoyceClockShift, 3.0);
  out.criteria.push_back({"front vs Martin & Moyce, clock +0.175 T: largest |Z - Z_ref| / Z_ref, T <= 3",
                          100 * shifted.max_error, 10.0, "%"});
  const double ours = (front_at(front, 2.950) - front_at(front, 1.602)) / (2.950 - 1.602);
  const double theirs = (front_at(mm, 2.950) - front_at(mm, 1.602)) / (2.950 - 1.602);
  out.criteria.push_back({"run-out speed dZ/dT over T 1.602-2.950 vs Martin & Moyce", 100 * std::abs(ours - theirs) / theirs,
                          10.0, "%"});
  out.criteria.push_back({"front vs Martin & Moyce, unshifted: largest error, T <= 3",
                          100 * front_error(front, mm, 0.0, 3.0).max_error, NAN, "%"});
  out.criteria.push_back({"front vs Koshizuka & Oka: largest error, T <= 3", 100 * front_error(front, ko, 0.0, 3.0).max_error,
                          NAN, "%"});

  Comparison plot{"dam_break_front", "Dam break (H = 2L): surge front", "T = t sqrt(2g/L)", "Z = x / L", {}};
  plot.curves.push_back({"Flotsam, dx 0.02", front, false});
  Curve late{"Martin & Moyce 1952, clock +0.175", {}, true};
  for (const auto& [Tm, Z] : mm)
    if (Tm - kMartinMoyceClockShift <= 3.0) late.points.emplace_back(Tm - kMartinMoyceClockShift, Z);
  Curve raw{"Martin & Moyce 1952", {}, true}, k{"Koshizuka & Oka 1996", {}, true};
  for (const auto& p : mm)
    if (p.first <= 3.0) raw.points.push_back(p);
  for (const auto& p : ko)
    if (p.first <= 3.0) k.points.push_back(p);
  plot.curves.push_back(std::move(late));
  plot.curves.push_back(std::move(raw));
  plot.curves.push_back(std::move(k));
  out.plots.push_back(std::move(plot));
  return out;
}

}  // namespace flotsam::cli
