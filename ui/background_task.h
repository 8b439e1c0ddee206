#pragma once

#include <QFuture>
#include <QFutureWatcher>
#include <QPromise>
#include <QtConcurrent/QtConcurrent>

#include <algorithm>
#include <functional>
#include <memory>

namespace hexamill::ui {

void lowerBackgroundThreadPriority(); // analysis.h

/// Runs `work(progress)` on Qt's thread pool at a lower priority than the GUI thread, for the
/// controllers of long work (analysis, placement, run from line). `work` gets a progress
/// callback taking 0..1 that returns false once the future is cancelled, and returns its
/// result or nullptr when it gave up; only a non-null result is reported. The future's
/// progress range is 0..1000.
template<class Result, class Work>
QFuture<std::shared_ptr<Result>> runInBackground(Work work)
{
    return QtConcurrent::run(
        [work = std::move(work)](QPromise<std::shared_ptr<Result>> &promise) mutable {
            lowerBackgroundThreadPriority();
            promise.setProgressRange(0, 1000);
            const std::function<bool(double)> progress = [&promise](double f) {
                promise.setProgressValue(int(std::clamp(f, 0.0, 1.0) * 1000.0));
                return !promise.isCanceled();
            };
            if (std::shared_ptr<Result> result = work(progress))
                promise.addResult(std::move(result));
        });
}

/// Cancels what `watcher` watches, if it still runs.
template<class T>
void cancelWatched(QFutureWatcher<T> &watcher)
{
    if (watcher.isRunning())
        watcher.cancel();
}

/// Forwards what `watcher` reports to `controller`'s signals progress(0..1), finished(result)
/// and cancelled() (also when the work gave up with no result), in the controller's thread.
template<class Controller, class Result>
void forwardWatcher(QFutureWatcher<std::shared_ptr<Result>> &watcher, Controller *controller)
{
    QObject::connect(&watcher, &QFutureWatcherBase::progressValueChanged, controller,
                     [controller](int v) { emit controller->progress(double(v) / 1000.0); });
    QObject::connect(&watcher, &QFutureWatcherBase::finished, controller, [&watcher, controller] {
        if (watcher.isCanceled() || watcher.future().resultCount() == 0 || !watcher.result()) {
            emit controller->cancelled();
            return;
        }
        emit controller->finished(watcher.result());
    });
}

} // namespace hexamill::ui
