// The fade used by transitions: the pose difference at a transition shrinks from all (u = 0)
// to nothing (u = 1) with zero slope at both ends. Synthesis applies it; the planner uses it
// to test the body where synthesis will put it.
#pragma once

namespace modus {

inline double transition_fade(double u) { return u >= 1.0 ? 0.0 : 1.0 - u * u * (3.0 - 2.0 * u); }

}  // namespace modus
