// The hand-over of a worker thread's result or progress to the GUI thread (internal): the one
// way the widgets' workers (planning, export, the 3D view's scene, the pose track, a segment's
// preview) reach the GUI.
//
// Qt's event queue would carry a queued call as well, but Debian's Qt is not built for
// ThreadSanitizer, which cannot see the queue's locking and would report every hand-over as a
// race (the tsan preset). Here the task passes through a std::mutex that ThreadSanitizer sees,
// so that everything the worker wrote before the hand-over is ordered before the task runs, and a
// real race around it is still reported.
#pragma once

#include <functional>

namespace bs::widgets::detail {

//! Runs `task` on the GUI thread's event loop, later, in the order of the calls; callable from
//! any thread. A task that needs its receiver checks it itself (a QPointer captured by value).
void postToGui(std::function<void()> task);

} // namespace bs::widgets::detail
