// Box<T>'s members (engine/core/box.hpp), for the one unit that instantiates Box<T> with T's
// definition in view: `template class Box<T>;`.
#pragma once

#include "engine/core/box.hpp"

namespace gs::engine {

template <class T>
Box<T>::Box()
    : p_(std::make_unique<T>()) {}
template <class T>
Box<T>::Box(const T& v)
    : p_(std::make_unique<T>(v)) {}
template <class T>
Box<T>::Box(const Box& o)
    : p_(std::make_unique<T>(*o.p_)) {}
template <class T>
Box<T>& Box<T>::operator=(const Box& o) {
    *p_ = *o.p_;
    return *this;
}
template <class T>
Box<T>& Box<T>::operator=(const T& v) {
    *p_ = v;
    return *this;
}
template <class T>
Box<T>::~Box() = default;

} // namespace gs::engine
