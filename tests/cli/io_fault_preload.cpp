// LD_PRELOAD helper of the I/O fault test (io_faults_test.cpp): with libfiu's POSIX wrappers
// (fiu_posix_preload.so, loaded after it) it makes the n-th call of one function fail with one
// errno. libfiu decides per call through an external callback, and this one counts the calls:
//   FORMBENCH_FAULT="<libfiu point> <n> <errno>"   e.g. "posix/io/rw/write 3 28"; n = 0 only counts
//   FORMBENCH_FAULT_REPORT=<file>                   gets "calls=<N> injected=<0|1>" at exit
// libfiu wraps no mkdir, so this helper adds one, as the point "posix/io/dir/mkdir".
#define FIU_ENABLE 1
#include <dlfcn.h>
#include <fcntl.h>
#include <fiu-control.h>
#include <fiu.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

std::atomic<long> g_calls{0};
std::atomic<bool> g_injected{false};
long g_fail_at = 0;

int count_and_decide(const char*, int*, void**, unsigned int*) {
  const long n = g_calls.fetch_add(1) + 1;
  if (n != g_fail_at) return 0;
  g_injected = true;
  return 1;
}

__attribute__((constructor)) void enable_fault() {
  const char* spec = std::getenv("FORMBENCH_FAULT");
  if (spec == nullptr) return;
  static char point[256];
  long err = 0;
  if (std::sscanf(spec, "%255s %ld %ld", point, &g_fail_at, &err) != 3) ::_exit(97);
  fiu_init(0);
  // failinfo is the errno the wrapper sets; the callback decides whether this call fails.
  if (fiu_enable_external(point, 1, reinterpret_cast<void*>(err), 0, count_and_decide) != 0) ::_exit(98);
}

// Written with raw system calls: the wrapped ones would count (and could fail) themselves.
__attribute__((destructor)) void write_report() {
  const char* file = std::getenv("FORMBENCH_FAULT_REPORT");
  if (file == nullptr) return;
  char text[64];
  const int n = std::snprintf(text, sizeof text, "calls=%ld injected=%d\n", g_calls.load(), g_injected ? 1 : 0);
  const long fd = ::syscall(SYS_openat, AT_FDCWD, file, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return;
  (void)::syscall(SYS_write, fd, text, n);
  (void)::syscall(SYS_close, fd);
}

}  // namespace

extern "C" int mkdir(const char* path, mode_t mode) {
  using Mkdir = int (*)(const char*, mode_t);
  static const Mkdir real = reinterpret_cast<Mkdir>(::dlsym(RTLD_NEXT, "mkdir"));
  if (fiu_fail("posix/io/dir/mkdir")) {
    errno = static_cast<int>(reinterpret_cast<long>(fiu_failinfo()));
    return -1;
  }
  return real(path, mode);
}
