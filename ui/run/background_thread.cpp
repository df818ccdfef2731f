#include "ui/run/background_thread.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#endif

namespace puttkin::ui {
namespace {
/// A nicer thread still progresses under load, unlike QThread::IdlePriority (SCHED_IDLE).
constexpr int kWorkerNiceness = 10;
}  // namespace

std::unique_ptr<QThreadPool> makeBackgroundPool() {
  auto pool = std::make_unique<QThreadPool>();
  pool->setMaxThreadCount(1);
  pool->setExpiryTimeout(0);
  return pool;
}

void yieldToTheGuiThread() {
#ifdef __linux__
  const auto thread = static_cast<id_t>(::syscall(SYS_gettid));
  errno = 0;
  const int current = ::getpriority(PRIO_PROCESS, thread);
  if (errno == 0) ::setpriority(PRIO_PROCESS, thread, current + kWorkerNiceness);
#endif
}

}  // namespace puttkin::ui
