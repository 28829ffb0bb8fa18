// Law unit 0 of kLawUnits: the time loop of the laws with index 0 modulo kLawUnits
// (engine/run/law_loop.hpp).
#include "engine/run/law_loop_impl.hpp"

namespace gs::engine {
GS_LAW_UNIT(0)
} // namespace gs::engine
