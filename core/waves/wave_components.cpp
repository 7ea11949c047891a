#include "waves/wave_components.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "waves/biesel_1951_wavemaker.hpp"
#include "waves/hasselmann_1973_spectrum.hpp"

namespace flotsam {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

void check(const SpectrumSampling& s) {
  if (!(s.peak_period > 0)) throw std::invalid_argument("peak period must be positive");
  if (!(s.gamma >= 1)) throw std::invalid_argument("gamma must be at least 1");
  if (!(s.lowest > 0) || !(s.highest > s.lowest)) throw std::invalid_argument("frequency range must be 0 < lowest < highest");
  if (s.count < 1) throw std::invalid_argument("at least one component");
}

// The spectrum's shape at the component frequencies (scale left out), and df.
struct Samples {
  std::vector<double> frequency, shape;  // [count] Hz, (shape units)
  double df = 0.0;                       // Hz
  double area = 0.0;                     // sum of shape df (the scale C = m0 / area)
};
Samples sample(const SpectrumSampling& s) {
  check(s);
  const double fp = 1.0 / s.peak_period;
  const double gamma = s.spectrum == SpectrumType::pierson_moskowitz ? 1.0 : s.gamma;
  Samples out;
  out.df = (s.highest - s.lowest) * fp / s.count;
  for (int n = 0; n < s.count; ++n) {
    const double f = s.lowest * fp + (n + 0.5) * out.df;
    out.frequency.push_back(f);
    out.shape.push_back(jonswap_shape(f, fp, gamma));
    out.area += out.shape.back() * out.df;
  }
  return out;
}

// Uniform on [0, 1) from the top 53 bits of a 64-bit draw: the same on every
// platform (std::mt19937_64's sequence is fixed by the standard; the
// standard distributions are not).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<WaveComponent> random_sea(const SpectrumSampling& s, double hs, std::uint64_t seed, double depth,
                                      double g) {
  if (!(hs > 0)) throw std::invalid_argument("significant wave height must be positive");
  const Samples p = sample(s);
  // a_n = sqrt(2 S_n df), scaled so that sum a_n^2 / 2 = m0 = Hs^2 / 16
  const double scale = hs * hs / 16.0 / p.area;  // C: S = C shape
  std::mt19937_64 rng(seed);
  std::vector<WaveComponent> out;
  for (std::size_t n = 0; n < p.frequency.size(); ++n) {
    const double omega = kTwoPi * p.frequency[n];
    out.push_back({omega, std::sqrt(2 * scale * p.shape[n] * p.df), kTwoPi * unit(rng), wavenumber(omega, depth, g)});
  }
  return out;
}

std::vector<WaveComponent> focused_group(const SpectrumSampling& s, double crest, double focus_distance,
                                         double focus_time, double depth, double g) {
  if (!(crest > 0)) throw std::invalid_argument("focused crest amplitude must be positive");
  const Samples p = sample(s);
  std::vector<WaveComponent> out;
  for (std::size_t n = 0; n < p.frequency.size(); ++n) {
    const double omega = kTwoPi * p.frequency[n];
    const double k = wavenumber(omega, depth, g);
    // a_n = A S_n df / sum S df; crests meet at (x_f, t_f)
    out.push_back({omega, crest * p.shape[n] * p.df / p.area, k * focus_distance - omega * focus_time, k});
  }
  return out;
}

double component_elevation(const std::vector<WaveComponent>& c, double distance, double t) {
  double eta = 0.0;
  for (const WaveComponent& w : c) eta += w.amplitude * std::cos(w.wavenumber * distance - w.omega * t - w.phase);
  return eta;
}

std::vector<StrokeComponent> paddle_strokes(const std::vector<WaveComponent>& c, bool flap, double depth) {
  std::vector<StrokeComponent> out;
  out.reserve(c.size());
  for (const WaveComponent& w : c) {
    const double kh = w.wavenumber * depth;
    const double height_over_stroke = flap ? flap_height_over_stroke(kh) : piston_height_over_stroke(kh);
    // S_n / 2 = a_n / (H/S): H_n = 2 a_n
    out.push_back({w.omega, w.amplitude / height_over_stroke, w.phase});
  }
  return out;
}

StrokeValues stroke_at(const std::vector<StrokeComponent>& c, double t) {
  StrokeValues v;
  for (const StrokeComponent& s : c) {
    const double a = s.omega * t + s.phase;
    const double sn = std::sin(a), cs = std::cos(a);
    v.x += s.half_stroke * sn;
    v.rate += s.half_stroke * s.omega * cs;
    v.acceleration -= s.half_stroke * s.omega * s.omega * sn;
  }
  return v;
}

}  // namespace flotsam
