// The one undo of a call that must change nothing when it fails (or ever, for a query): the
// mechanism's State as it was at construction comes back when the guard leaves its scope, by an
// exception or a return, unless the call kept what it did (keep()).
#pragma once

#include "mechanism.hpp"

namespace kj {

class StateGuard {
public:
    explicit StateGuard(Mechanism& m) : m_(m) { m_.save_state(saved_); }
    ~StateGuard() {
        if (kept_) return;
        try {
            m_.restore_state(saved_);
        } catch (...) {
            // Unreachable: no guarded call changes the topology, so only an allocation failure while
            // copying the targets back could throw, and a destructor must not.
        }
    }
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;

    void keep() { kept_ = true; }
    const State& saved() const { return saved_; }

private:
    Mechanism& m_;
    State saved_;
    bool kept_ = false;
};

}  // namespace kj
