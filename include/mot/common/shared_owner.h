#pragma once
// Lifetimes: an object built on a model or on Contacts (every task, constraint, Contacts, InverseDynamics)
// shares the ownership of what it references, so it cannot outlive it: a stack may keep a task after the
// caller dropped the model, and the model lives on. Models and Contacts are therefore owned by a
// std::shared_ptr (mot::model::loadModel returns one; std::make_shared<mot::force::Contacts>(model, ...)),
// and ownerOf() takes that ownership at construction. An object that no shared_ptr owns (on the stack, in
// a unique_ptr) is refused there by name, instead of being referenced and left to dangle.
#include <memory>
#include <stdexcept>
#include <string>

namespace mot {

/// A shared ownership of `object` (which derives from std::enable_shared_from_this). Throws
/// std::invalid_argument naming `who` and `what` ("task 'com'", "model") when no shared_ptr owns it.
template <class T>
std::shared_ptr<const T> ownerOf(const T& object, const std::string& who, const char* what) {
  if (auto owner = object.weak_from_this().lock()) return std::static_pointer_cast<const T>(owner);
  throw std::invalid_argument(who + ": its " + what +
                              " must be owned by a std::shared_ptr (mot::model::loadModel returns one; "
                              "std::make_shared<mot::force::Contacts>(model, links) for contacts), so that it "
                              "cannot be destroyed while this still references it");
}

}  // namespace mot
