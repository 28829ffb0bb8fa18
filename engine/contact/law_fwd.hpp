// The chosen contact law as a type a header can hold without the registry: AnyLaw (every law of
// the registry, engine/contact/registry.hpp) behind a Box (engine/core/box.hpp), instantiated in
// engine/run/engine.cpp. The Engine holds one, so that the units that include engine.hpp (the
// set-up's callers in analysis/ and study/) do not rebuild when a part changes.
#pragma once

#include "engine/core/box.hpp"

namespace gs::engine::contact {

struct AnyLaw;
using LawBox = Box<AnyLaw>;

} // namespace gs::engine::contact
