// Exit codes of the flotsam command line (the CLI contract in design.md).
#pragma once

namespace flotsam::cli {

inline constexpr int kExitOk = 0;         // the command did what was asked
inline constexpr int kExitBadInput = 1;   // bad case file, bad usage, or output not writable
inline constexpr int kExitDiverged = 2;   // the run diverged; what was written so far is kept
inline constexpr int kExitValidationFailed = 3;  // flotsam validate: a criterion failed (or a case could not run)
inline constexpr int kExitInterrupted = 128;  // + the signal: stopped by SIGINT (130) or SIGTERM (143), output kept

}  // namespace flotsam::cli
