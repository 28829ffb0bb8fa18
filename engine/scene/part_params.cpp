// PartParamsBox (engine/contact/choices.hpp): the one unit of the scene library that needs the
// contact parts' parameter types.
#include "engine/contact/choices.hpp"

#include "engine/contact/registry.hpp"

namespace gs::engine::contact {

PartParamsBox::PartParamsBox()
    : p_(std::make_unique<PartParams>()) {}
PartParamsBox::PartParamsBox(const PartParamsBox& o)
    : p_(std::make_unique<PartParams>(*o.p_)) {}
PartParamsBox& PartParamsBox::operator=(const PartParamsBox& o) {
    if (this != &o) *p_ = *o.p_;
    return *this;
}
PartParamsBox::~PartParamsBox() = default;

} // namespace gs::engine::contact
