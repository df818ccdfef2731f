#pragma once
// Background work that may run on a thread the GUI thread outranks: on this 2-core class of
// machine, with a build or a batch beside it, a worker at the GUI thread's priority takes its
// turns and the window stalls (measured while exporting the report: 45-91 ms; nicer: 22-43
// ms). The report export uses it; the pipeline runner does not: its stalls come from taking
// in results on the GUI thread, and a nicer optimiser only ran twice as long beside a build.

#include <QThreadPool>

#include <memory>

namespace puttkin::ui {

/// A pool of one thread that ends as soon as it is idle, so what is done to it (its
/// niceness) ends with the job. Run the work with QtConcurrent::run(pool.get(), ...).
std::unique_ptr<QThreadPool> makeBackgroundPool();

/// Makes the calling thread nicer than the GUI thread (Linux: nice +10 for this thread only;
/// elsewhere nothing). Call it first thing on a background pool's thread: an unprivileged
/// thread cannot undo it.
void yieldToTheGuiThread();

}  // namespace puttkin::ui
