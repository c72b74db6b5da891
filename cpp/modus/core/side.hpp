// The two sides of the body, as the character sees them.
#pragma once

namespace modus {

enum class Side { Left = 0, Right = 1 };

}  // namespace modus
