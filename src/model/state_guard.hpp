// The one undo of a call that must change nothing when it fails (or ever, for a query): the State
// as it was at construction comes back when the guard leaves its scope, by an exception or a
// return, unless the call kept what it did (keep()).
#pragma once

#include "state.hpp"

namespace kj {

class StateGuard {
public:
    explicit StateGuard(State& state) : state_(state), saved_(state) {}
    ~StateGuard() {
        if (kept_) return;
        try {
            state_.restore(saved_);
        } catch (...) {
            // Unreachable: the snapshot has the state's own sizes, so only an allocation failure while
            // copying the targets back could throw, and a destructor must not.
        }
    }
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;

    void keep() { kept_ = true; }
    const State& saved() const { return saved_; }

private:
    State& state_;
    State saved_;
    bool kept_ = false;
};

}  // namespace kj
