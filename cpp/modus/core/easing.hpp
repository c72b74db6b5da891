// Easing: the one smoothstep the core eases with, and the fade built on it. Transitions fade a
// pose difference out with it, arm paths ease in with it, layers blend in and out with it.
#pragma once

namespace modus {

// 0 at u = 0, 1 at u = 1, zero slope at both ends (u in [0, 1]; the caller clamps).
inline double smoothstep(double u) { return u * u * (3.0 - 2.0 * u); }

// The share of a difference left at u: all of it at u = 0, none from u = 1 on, with zero slope
// at both ends. Synthesis fades transitions with it; the planner uses it to test the body where
// synthesis will put it.
inline double fade_out(double u) { return u >= 1.0 ? 0.0 : 1.0 - smoothstep(u); }

}  // namespace modus
