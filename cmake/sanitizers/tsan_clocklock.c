// Linked into every executable of the TSan tree only (SONOSERVO_SANITIZE=thread, see
// cmake/SonoservoTargetFlags.cmake and docs/sanitizers.md).
//
// libstdc++ implements std::timed_mutex / std::recursive_timed_mutex::try_lock_until(steady_clock)
// with pthread_mutex_clocklock (glibc >= 2.30). GCC 12's ThreadSanitizer does not intercept that
// function, so it never sees those locks, only their unlocks: every Fast DDS writer and reader mutex
// (taken that way inside libfastrtps) then looks unlocked, which gives "unlock of an unlocked mutex"
// reports and hides the happens-before edges the mutex really provides. Defining the function here
// interposes it for every library of the process (the executable is searched first), and
// pthread_mutex_timedlock, which TSan does intercept, does the locking with the same deadline.
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <pthread.h>
#include <time.h>

int pthread_mutex_clocklock(pthread_mutex_t* mutex, clockid_t clock, const struct timespec* deadline) {
  if (clock == CLOCK_REALTIME) return pthread_mutex_timedlock(mutex, deadline);
  // Same remaining time, expressed on CLOCK_REALTIME (the only clock timedlock takes).
  struct timespec now_clock, now_real;
  clock_gettime(clock, &now_clock);
  clock_gettime(CLOCK_REALTIME, &now_real);
  long long remaining_ns = (long long)(deadline->tv_sec - now_clock.tv_sec) * 1000000000LL +
                           (deadline->tv_nsec - now_clock.tv_nsec);
  if (remaining_ns < 0) remaining_ns = 0;
  long long real_ns = (long long)now_real.tv_nsec + remaining_ns % 1000000000LL;
  struct timespec real_deadline;
  real_deadline.tv_sec = now_real.tv_sec + (time_t)(remaining_ns / 1000000000LL) + (time_t)(real_ns / 1000000000LL);
  real_deadline.tv_nsec = (long)(real_ns % 1000000000LL);
  return pthread_mutex_timedlock(mutex, &real_deadline);
}
