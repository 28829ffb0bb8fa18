// The registry: one type list of parts per slot, and the closed set of laws generated from them
// (their cartesian product, less the combinations that differ in nothing: a clamp without
// damping), with the scene choices and law names derived from the parts' names. The law is
// chosen once at set-up (select_law) and visited outside the time loop. To add a part: put it
// in its slot's list below (docs/contact-laws.md, "To add a contact-law part").
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

#include "engine/contact/choices.hpp"
#include "engine/contact/law.hpp"
#include "engine/contact/parts/constant_torque.hpp"
#include "engine/contact/parts/mindlin.hpp"

namespace gs::engine::contact {

using NormalParts = TypeList<Hertz>;
using DampingParts = TypeList<NoDamping, Viscoelastic>;
using ClampParts = TypeList<ClampZero, NoClamp>;
/// In the order of TangentialLaw (choices.hpp; checked below).
using TangentialChoices =
    TypeList<TangentialChoice<NoTangential>, TangentialChoice<HaffWerner>,
             TangentialChoice<HaffWerner, PaperTorques>, TangentialChoice<CundallStrack>,
             TangentialChoice<HaffWerner, PaperSlip>, TangentialChoice<Mindlin>>;
/// The first is the default (no rolling resistance).
using RollingParts = TypeList<NoRolling, ConstantTorque>;

namespace lists {

template <class List>
struct Size;
template <class... T>
struct Size<TypeList<T...>> : std::integral_constant<std::size_t, sizeof...(T)> {};

template <class T, class List>
struct IndexOf;
template <class T, class... U>
struct IndexOf<T, TypeList<T, U...>> : std::integral_constant<std::size_t, 0> {};
template <class T, class V, class... U>
struct IndexOf<T, TypeList<V, U...>>
    : std::integral_constant<std::size_t, 1 + IndexOf<T, TypeList<U...>>::value> {};

template <class List>
struct Front;
template <class T, class... U>
struct Front<TypeList<T, U...>> {
    using type = T;
};

/// A combination differs from another in nothing when it names a clamp without damping.
template <class Law>
constexpr bool distinct() {
    return Law::damping::enabled ||
           std::is_same_v<typename Law::clamp, typename Front<ClampParts>::type>;
}

template <class Law>
using Keep = std::conditional_t<distinct<Law>(), std::tuple<Law>, std::tuple<>>;

/// std::tuple of the distinct ContactLaw<chosen..., one of each remaining list...>.
template <class Chosen, class... Lists>
struct Product;
template <class... P>
struct Product<TypeList<P...>> {
    using type = Keep<ContactLaw<P...>>;
};
template <class... P, class... X, class... Rest>
struct Product<TypeList<P...>, TypeList<X...>, Rest...> {
    using type = decltype(std::tuple_cat(
        std::declval<typename Product<TypeList<P..., X>, Rest...>::type>()...));
};

template <class Tuple>
struct ToVariant;
template <class... L>
struct ToVariant<std::tuple<L...>> {
    using type = std::variant<L...>;
};

template <class List>
struct TangentialParts;
template <class... C>
struct TangentialParts<TypeList<C...>> {
    using type = TypeList<typename C::tangential...>;
};

/// Every part of every slot, in one list (a tangential part once per torque convention).
template <class... Lists>
struct Flatten;
template <class... P>
struct Flatten<TypeList<P...>> {
    using type = TypeList<P...>;
};
template <class... P, class... Q, class... Rest>
struct Flatten<TypeList<P...>, TypeList<Q...>, Rest...> {
    using type = typename Flatten<TypeList<P..., Q...>, Rest...>::type;
};
using AllParts =
    typename Flatten<NormalParts, DampingParts, ClampParts,
                     typename TangentialParts<TangentialChoices>::type, RollingParts>::type;

template <class P>
concept DeclaresKeys = requires {
    P::keys;
};
template <class P>
struct ParamsOf {
    using type = std::tuple<>;
};
template <DeclaresKeys P>
struct ParamsOf<P> {
    using type = std::tuple<typename P::Params>;
};
template <class List>
struct Keyed;
template <class... P>
struct Keyed<TypeList<P...>> {
    using params = decltype(std::tuple_cat(std::declval<typename ParamsOf<P>::type>()...));
    using parts = decltype(std::tuple_cat(
        std::declval<std::conditional_t<DeclaresKeys<P>, std::tuple<P>, std::tuple<>>>()...));
};

template <class List>
struct Names;
template <class... P>
struct Names<TypeList<P...>> {
    /// A part's scene name; the empty part of a slot is "none".
    template <class Q>
    static constexpr const char* one() {
        return std::string_view(Q::name).empty() ? "none" : Q::name;
    }
    static constexpr std::array<const char*, sizeof...(P)> value{one<P>()...};
};

} // namespace lists

/// Every law: the product of the slot lists, a std::variant of (empty) law types. A class of its
/// own rather than an alias so that a header can name it without this one
/// (engine/contact/law_fwd.hpp: the Engine holds the chosen law in a Box); std::visit takes it as
/// its variant.
struct AnyLaw
    : lists::ToVariant<typename lists::Product<TypeList<>, NormalParts, DampingParts, ClampParts,
                                               TangentialChoices, RollingParts>::type>::type {
    using Variant =
        lists::ToVariant<typename lists::Product<TypeList<>, NormalParts, DampingParts, ClampParts,
                                                 TangentialChoices, RollingParts>::type>::type;
    using Variant::Variant;
    AnyLaw() = default;
};
/// The number of laws and the law at index I of AnyLaw.
inline constexpr std::size_t law_count = std::variant_size_v<AnyLaw::Variant>;
template <std::size_t I>
using LawAt = std::variant_alternative_t<I, AnyLaw::Variant>;

/// The scene-wide parameters of every part that declares scene keys (Part::keys), one
/// Part::Params each (a part with keys must appear in one slot list once); held by the scene
/// (MaterialSpec::parts) and by the recipe.
struct PartParams : lists::Keyed<lists::AllParts>::params {};
/// std::tuple of the parts that declare scene keys (the scene schema adds their keys).
using KeyedParts = typename lists::Keyed<lists::AllParts>::parts;

/// Scene names of material.rolling, in the order of RollingParts ("none" first).
inline constexpr auto rolling_names = lists::Names<RollingParts>::value;
/// Index of a rolling part in RollingParts (its material.rolling value).
template <class Part>
inline constexpr int rolling_index = static_cast<int>(lists::IndexOf<Part, RollingParts>::value);

namespace lists {
/// Scene name of one tangential choice: the part's name (or "none") and the torque suffix,
/// joined at compile time.
template <class C>
struct ChoiceName {
    static constexpr std::string_view base =
        C::tangential::enabled ? std::string_view(C::tangential::name) : std::string_view("none");
    static constexpr std::string_view suffix = C::torques::suffix;
    static constexpr auto buf = [] {
        std::array<char, base.size() + suffix.size() + 1> b{};
        std::size_t n = 0;
        for (const char ch : base)
            b[n++] = ch;
        for (const char ch : suffix)
            b[n++] = ch;
        return b;
    }();
    static constexpr std::string_view value{buf.data(), base.size() + suffix.size()};
};
template <class List>
struct TangentialNames;
template <class... C>
struct TangentialNames<TypeList<C...>> {
    static constexpr std::array<std::string_view, sizeof...(C)> value{ChoiceName<C>::value...};
};
} // namespace lists

/// Scene names of material.tangential, in the order of TangentialChoices (and TangentialLaw):
/// the part's name and the torque convention's suffix ("haff_werner_paper"), "none" for no
/// tangential part.
inline constexpr auto tangential_names = lists::TangentialNames<TangentialChoices>::value;

// TangentialLaw (choices.hpp) lists the choices in the order of TangentialChoices.
static_assert(tangential_names.size() == 6 &&
                  tangential_names[int(TangentialLaw::none)] == "none" &&
                  tangential_names[int(TangentialLaw::haff_werner)] == "haff_werner" &&
                  tangential_names[int(TangentialLaw::haff_werner_paper)] == "haff_werner_paper" &&
                  tangential_names[int(TangentialLaw::cundall_strack)] == "cundall_strack" &&
                  tangential_names[int(TangentialLaw::haff_werner_paper_slip)] ==
                      "haff_werner_paper_slip" &&
                  tangential_names[int(TangentialLaw::mindlin)] == "mindlin",
              "TangentialLaw (engine/contact/choices.hpp) must follow TangentialChoices");

/// Scene name of a tangential choice (material.tangential), see tangential_names.
inline std::string tangential_name(TangentialLaw t) {
    return std::string(tangential_names[static_cast<std::size_t>(t)]);
}
inline constexpr std::size_t tangential_count = lists::Size<TangentialChoices>::value;

/// Whether the rolling part at `index` of RollingParts asks for a torque with these
/// parameters (mu_roll > 0 somewhere); false for index 0 (none) and out-of-range indices.
inline bool rolling_active(int index, const PartParams& parts) {
    bool on = false;
    [&]<class... R>(TypeList<R...>) {
        std::size_t k = 0;
        ((on |= (static_cast<int>(k++) == index && R::active(parts))), ...);
    }(RollingParts{});
    return on;
}

/// Call f.template operator()<C>() for the tangential choice C at `index` of TangentialChoices
/// (nothing for an index outside it): the one dispatch from a scene's choice to a part's type.
template <class F>
void with_tangential(std::size_t index, F&& f) {
    [&]<class... C>(TypeList<C...>) {
        std::size_t k = 0;
        ((k++ == index ? f.template operator()<C>() : void()), ...);
    }(TangentialChoices{});
}

/// Whether tangential choice t gives any friction with these parameters (the part's `active`:
/// Haff-Werner needs mu > 0 and gamma_s > 0 at some contact type, a spring only mu > 0).
template <class R>
bool tangential_active(TangentialLaw t, const R& recipe, double mu, double mu_wall) {
    bool on = false;
    with_tangential(static_cast<std::size_t>(t),
                    [&]<class C>() { on = C::tangential::active(recipe, mu, mu_wall); });
    return on;
}
/// The slip-relaxation rate of choice t's dashpot (its `viscous_rate`, 1/s; the larger of the
/// grain and wall values).
template <class R>
double tangential_viscous_rate(TangentialLaw t, const R& recipe) {
    double g = 0.0;
    with_tangential(static_cast<std::size_t>(t),
                    [&]<class C>() { g = C::tangential::viscous_rate(recipe); });
    return g;
}
/// Stiffness of choice t's stuck tangential spring for a pair of this shape (dyn/cm; 0 without
/// a spring): the part's `reference_stiffness`.
template <class R>
double tangential_stiffness(TangentialLaw t, const R& recipe, const PairShape& s) {
    double k = 0.0;
    with_tangential(static_cast<std::size_t>(t), [&]<class C>() {
        if constexpr (C::tangential::stores_energy)
            k = C::tangential::reference_stiffness(recipe, s);
    });
    return k;
}

/// What the contact history keeps for law L (its tangential part's State and constants).
template <class L>
HistoryLayout history_layout() {
    return L::history_layout(
        static_cast<int>(lists::IndexOf<typename L::tangential_choice, TangentialChoices>::value));
}

/// What the contact history keeps for the chosen law.
inline HistoryLayout history_layout(const AnyLaw& law) {
    return std::visit([](const auto& l) { return history_layout<std::decay_t<decltype(l)>>(); },
                      law);
}

/// Index of part P in slot list List (a LawChoice entry).
template <class P, class List>
inline constexpr std::size_t index_in = lists::IndexOf<P, List>::value;

/// One part of each slot, as its index in the slot's list (NormalParts, DampingParts, ClampParts,
/// TangentialChoices, RollingParts), the first of each by default.
struct LawChoice {
    std::size_t normal = 0, damping = 0, clamp = 0, tangential = 0, rolling = 0;
    bool operator==(const LawChoice&) const = default;
};
/// The choice a law of AnyLaw is made of (the clamp as chosen only with damping, else the first).
template <class L>
constexpr LawChoice choice_of() {
    return {lists::IndexOf<typename L::normal_part, NormalParts>::value,
            lists::IndexOf<typename L::damping, DampingParts>::value,
            lists::IndexOf<typename L::clamp, ClampParts>::value,
            lists::IndexOf<typename L::tangential_choice, TangentialChoices>::value,
            lists::IndexOf<typename L::rolling, RollingParts>::value};
}
/// The law of AnyLaw made of choice c, generated from the slot lists: the clamp only matters
/// with damping (a law without damping is listed once, with the first clamp). An index outside
/// its list gives the first law.
inline AnyLaw select_law(LawChoice c) {
    bool damped = false;
    [&]<class... D>(TypeList<D...>) {
        std::size_t k = 0;
        ((damped |= (k++ == c.damping && D::enabled)), ...);
    }(DampingParts{});
    if (!damped) c.clamp = 0;
    AnyLaw out;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        bool found = false;
        auto try_one = [&]<class Law>(Law law) {
            if (!found && choice_of<Law>() == c) {
                out = law;
                found = true;
            }
        };
        (try_one(LawAt<I>{}), ...);
    }
    (std::make_index_sequence<law_count>{});
    return out;
}

/// The law for a scene, by flags (a LawChoice of them): damping iff some contact has gamma_n > 0;
/// the tangential part as asked (the caller passes `none` when no contact has friction); the clamp
/// policy only matters with damping (the elastic force is never attractive); the rolling part at
/// `rolling` of RollingParts (0: none; the caller passes 0 when rolling_active is false).
inline AnyLaw select_law(bool damping, bool clamp_zero, TangentialLaw t, int rolling = 0) {
    LawChoice c;
    c.damping = damping ? index_in<Viscoelastic, DampingParts> : index_in<NoDamping, DampingParts>;
    c.clamp = clamp_zero ? index_in<ClampZero, ClampParts> : index_in<NoClamp, ClampParts>;
    c.tangential = static_cast<std::size_t>(t);
    c.rolling = static_cast<std::size_t>(rolling);
    return select_law(c);
}

/// Haff-Werner friction or none (the laws of two-body probes and tests).
inline AnyLaw select_law(bool damping, bool clamp_zero, bool friction) {
    return select_law(damping, clamp_zero,
                      friction ? TangentialLaw::haff_werner : TangentialLaw::none);
}

/// Name of the chosen law, recorded in the run file ("hertz+viscoelastic+clamp0+haff_werner").
inline std::string law_name(const AnyLaw& law) {
    return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::name(); }, law);
}

} // namespace gs::engine::contact
