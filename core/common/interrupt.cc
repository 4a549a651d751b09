#include "core/common/interrupt.h"

#include <atomic>

namespace suspopt {
namespace {

std::atomic<bool> requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler sets the flag");

}  // namespace

void RequestInterrupt() noexcept { requested.store(true, std::memory_order_relaxed); }
bool InterruptRequested() noexcept { return requested.load(std::memory_order_relaxed); }
void ClearInterrupt() noexcept { requested.store(false, std::memory_order_relaxed); }

}  // namespace suspopt
