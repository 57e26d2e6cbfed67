// Time spent in collision checks while planning, for benchmarks/native_ab.py share: how much of a
// plan the checker takes, so how much faster checks alone could make it. Compiled in only with
// -DHP_CHECK_TIMERS (native_ab.py build --timers); otherwise CheckTimer is empty and costs nothing.
#pragma once

#ifdef HP_CHECK_TIMERS
#include <atomic>
#include <chrono>
#include <cstdint>
#endif

namespace hp {

#ifdef HP_CHECK_TIMERS
inline constexpr bool kCheckTimers = true;
// nanoseconds in the outermost checks of every thread so far
inline std::atomic<std::uint64_t> check_nanoseconds{0};

// Times its scope unless an outer CheckTimer of the same thread already does (a motion
// check asks the state validity checker for its end state).
class CheckTimer {
public:
    CheckTimer() : outer_(depth()++ == 0) {
        if (outer_) start_ = std::chrono::steady_clock::now();
    }
    ~CheckTimer() {
        --depth();
        if (!outer_) return;
        const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_);
        check_nanoseconds.fetch_add(static_cast<std::uint64_t>(ns.count()), std::memory_order_relaxed);
    }
    CheckTimer(const CheckTimer&) = delete;
    CheckTimer& operator=(const CheckTimer&) = delete;

private:
    static int& depth() {
        thread_local int d = 0;
        return d;
    }
    bool outer_;
    std::chrono::steady_clock::time_point start_;
};
inline double checkSeconds() { return 1e-9 * static_cast<double>(check_nanoseconds.load()); }
#else
inline constexpr bool kCheckTimers = false;
struct CheckTimer {
    CheckTimer() {}  // (user-provided, so a const one needs no initializer)
};
inline double checkSeconds() { return 0.0; }
#endif

}  // namespace hp
