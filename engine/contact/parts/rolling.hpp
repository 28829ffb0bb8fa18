// Rolling slot: a torque resisting the relative rotation omega_i - omega_j of the two bodies
// (omega_j = 0 at walls). NoRolling, the default, adds no code, no loads and no keys. A rolling
// part declares: name (the scene's material.rolling value and the law-name suffix), Params
// with its scene `keys`, `active` (whether a scene's values ask for any torque), the
// per-contact-class constants `consts`, and torque(), whose power M (omega_i - omega_j) <= 0 is
// its ledger term (added to the tangential dissipation).
#pragma once

namespace gs::engine::contact {

struct NoRolling {
    static constexpr const char* name = "";
    static constexpr bool enabled = false;
    struct Consts {};
    template <class Parts>
    static bool active(const Parts&) {
        return false;
    }
    template <class Parts>
    static Consts consts(const Parts&, bool) {
        return {};
    }
    static double torque(const Consts&, double, double, double) { return 0.0; }
};

} // namespace gs::engine::contact
