// Box2D 2.4.1 times every island of every step with gettimeofday() for its b2Profile,
// and with robots that do not touch each other every robot is an island: measured here,
// the timers were about 190 ns of 310 ns per robot-step. formsim never reads b2Profile,
// so these definitions take the place of libbox2d's own (the library calls b2Timer
// through the dynamic linker, and a definition in the program comes first). The cost:
// b2World::GetProfile() reports zeros. Turn off with -DFORMSIM_QUIET_BOX2D_TIMERS=OFF.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace formsim::engine {
// Referenced by PhysicsWorld so that the linker always keeps this object file.
void linkQuietBox2DTimers() {}
}  // namespace formsim::engine
