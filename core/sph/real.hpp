// The one place that fixes the storage type of particle fields, so a float
// build is a change here, not a rewrite. The dimension is a template
// parameter of the algorithms (D = 2 or 3; see particles.hpp): one source
// serves both, and the 2D instantiation carries no z.
#pragma once

namespace flotsam {

using Real = double;             // storage type of particle fields

// The dimensions the core is instantiated for.
inline constexpr bool valid_dimension(int d) { return d == 2 || d == 3; }

}  // namespace flotsam
