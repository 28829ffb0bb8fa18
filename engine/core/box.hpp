// Box<T>: a T held behind a pointer with value semantics (deep copies), so that a type holding
// one needs only T's declaration. The members are defined in box_impl.hpp, which one unit that
// sees T's definition includes and instantiates (`template class Box<T>;`): a header can then
// hold a T without including T's header, and editing that header rebuilds only the units that
// use T (ARCHITECTURE.md, the engine's compile coupling).
#pragma once

#include <memory>

namespace gs::engine {

template <class T>
class Box {
  public:
    Box(); // a value-initialised T
    Box(const T& v);
    Box(const Box& o);
    Box& operator=(const Box& o);
    Box& operator=(const T& v);
    ~Box();
    T& get() { return *p_; }
    const T& get() const { return *p_; }
    T* operator->() { return p_.get(); }
    const T* operator->() const { return p_.get(); }
    T& operator*() { return *p_; }
    const T& operator*() const { return *p_; }

  private:
    std::unique_ptr<T> p_;
};

} // namespace gs::engine
