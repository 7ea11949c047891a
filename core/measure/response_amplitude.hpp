// A body's response to a regular wave: the amplitude and phase of the first
// harmonic of one degree of freedom's record at the wave's period, over a
// window cut to a whole number of periods (so the least-squares fit of
// wave_record.hpp is the Fourier coefficient). The response amplitude
// operator (RAO) is that amplitude over the wave's amplitude H / 2.
#pragma once

#include "measure/wave_record.hpp"

namespace flotsam {

struct ResponseAmplitude {
  double amplitude = 0.0;  // |C_1|, the record's unit (m or rad)
  double phase = 0.0;      // arg C_1, rad: the record ~ amplitude cos(omega t + phase)
  double from = 0.0;       // the window used, s: [to - periods T, to]
  double to = 0.0;
  int periods = 0;         // whole periods in the window (0: the record is too short)
};

// First harmonic of `record` at `period` (s) over the last whole number of
// periods in [from, to] (to clipped to the record's end). periods = 0 and
// amplitude NaN when fewer than one whole period fits.
ResponseAmplitude response_amplitude(const WaveRecord& record, double period, double from, double to);

}  // namespace flotsam
