#include <normgen/explore/sweep.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include <normgen/explore/lane_engine.hpp>

namespace normgen::explore {

ref::LineSetup line_setup(const LinePoint& line) {
    return patent_setup(line.na, line.nb, line.pixels, ref::ArithConfig{});
}

SweepResult run_point(const LineInput& line, const FormPoint& point, double threshold_shade8, bool trace_pixels) {
    SweepResult result;
    if (trace_pixels) result.trace.reserve(static_cast<std::size_t>(line.setup.pixels));
    LineMetrics metrics(line.ideal, point.arith.frac_bits(), threshold_shade8, trace_pixels ? &result.trace : nullptr);
    point.form->run(line, point.arith, metrics);
    result.summary = metrics.summary();
    result.cost = point.form->cost(point.arith, line.setup.pixels);
    return result;
}

namespace {
// Shared state of one run: a queue of work units (a line and a slice of its configurations).
class SweepJob {
public:
    SweepJob(const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points, const SweepOptions& options,
             std::vector<SweepResult>& results)
        : lines_(lines), points_(points), options_(options), results_(results) {
        const std::size_t threads = static_cast<std::size_t>(std::max(1, options.threads));
        // Enough units to keep every thread busy; as few as that, since each new line costs a slerp table.
        const std::size_t wanted = (4 * threads + lines.size() - 1) / std::max<std::size_t>(1, lines.size());
        chunks_per_line_ = std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(1, points.size()));
        chunk_size_ = (points.size() + chunks_per_line_ - 1) / chunks_per_line_;
        units_ = points.empty() ? 0 : lines.size() * chunks_per_line_;
    }

    void work() {
        std::size_t cached_line = lines_.size();
        std::unique_ptr<IdealLine> ideal;
        ref::LineSetup setup;
        try {
            for (std::size_t unit; !stop_ && (unit = next_unit_++) < units_;) {
                const std::size_t line = unit / chunks_per_line_, chunk = unit % chunks_per_line_;
                if (line != cached_line) {
                    setup = line_setup(lines_[line]);
                    setup.device_guard_bits = options_.setup_guard_bits;
                    ideal = std::make_unique<IdealLine>(setup);
                    cached_line = line;
                }
                const LineInput input{setup, *ideal};
                const std::size_t end = std::min(points_.size(), (chunk + 1) * chunk_size_);
                Batch batch;
                for (std::size_t p = chunk * chunk_size_; p < end && !stop_; ++p) {
                    if (options_.lane_engine && !options_.trace_pixels &&
                        options_.setup_guard_bits == ref::setup_exact && lane_eligible(points_[p])) {
                        batch.index[batch.count++] = p;
                        if (batch.count == lane_count) run_batch(input, line, batch);
                        continue;
                    }
                    results_[p * lines_.size() + line] =
                        run_point(input, points_[p], options_.threshold_shade8, options_.trace_pixels);
                    ++points_done_;
                    normals_done_ += setup.pixels;
                }
                if (batch.count > 0 && !stop_) run_batch(input, line, batch);
                finish_unit();
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!error_) error_ = std::current_exception();
            stop_ = true;
            done_.notify_all();
        }
    }

    // Waits for the workers, reporting progress every interval; rethrows a worker's exception.
    void supervise(const std::chrono::steady_clock::time_point start) {
        const auto interval = std::chrono::duration<double>(options_.progress_interval_s);
        std::unique_lock<std::mutex> lock(mutex_);
        while (!stop_ && units_finished_ < units_) {
            done_.wait_for(lock, interval);
            if (options_.progress && !stop_ && units_finished_ < units_) {
                lock.unlock();
                try {
                    options_.progress(progress(start));
                } catch (...) {  // the caller stops the sweep (Ctrl-C in Python): the workers finish early
                    lock.lock();
                    if (!error_) error_ = std::current_exception();
                    stop_ = true;
                    return;
                }
                lock.lock();
            }
        }
    }

    SweepProgress progress(const std::chrono::steady_clock::time_point start) const {
        SweepProgress p;
        p.points_done = points_done_;
        p.points_total = static_cast<long long>(lines_.size()) * static_cast<long long>(points_.size());
        p.normals_done = normals_done_;
        p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return p;
    }

    std::exception_ptr error() const { return error_; }

private:
    // Lane-eligible points of one line waiting for the lane engine.
    struct Batch {
        std::size_t index[lane_count];
        int count = 0;
    };

    void run_batch(const LineInput& input, std::size_t line, Batch& batch) {
        if (batch.count == 1) {  // a lone point gains nothing from lanes (one configuration per line)
            results_[batch.index[0] * lines_.size() + line] =
                run_point(input, points_[batch.index[0]], options_.threshold_shade8, false);
            ++points_done_;
            normals_done_ += input.setup.pixels;
            batch.count = 0;
            return;
        }
        const FormPoint* points[lane_count];
        LineSummary summaries[lane_count];
        for (int k = 0; k < batch.count; ++k) points[k] = &points_[batch.index[k]];
        run_patent_lanes(input, points, batch.count, options_.threshold_shade8, summaries);
        for (int k = 0; k < batch.count; ++k) {
            SweepResult& r = results_[batch.index[k] * lines_.size() + line];
            r.summary = summaries[k];
            r.cost = points[k]->form->cost(points[k]->arith, input.setup.pixels);
        }
        points_done_ += batch.count;
        normals_done_ += batch.count * input.setup.pixels;
        batch.count = 0;
    }

    void finish_unit() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (++units_finished_ == units_) done_.notify_all();
    }

    const std::vector<LinePoint>& lines_;
    const std::vector<FormPoint>& points_;
    const SweepOptions& options_;
    std::vector<SweepResult>& results_;
    std::size_t chunks_per_line_ = 1, chunk_size_ = 1, units_ = 0, units_finished_ = 0;
    std::atomic<std::size_t> next_unit_{0};
    std::atomic<long long> points_done_{0}, normals_done_{0};
    std::atomic<bool> stop_{false};
    std::mutex mutex_;
    std::condition_variable done_;
    std::exception_ptr error_;
};
}  // namespace

std::vector<SweepResult> run_sweep(const std::vector<LinePoint>& lines, const std::vector<FormPoint>& points,
                                   const SweepOptions& options) {
    std::vector<SweepResult> results(lines.size() * points.size());
    SweepJob job(lines, points, options, results);
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> workers;
    for (int i = 0; i < std::max(1, options.threads); ++i) workers.emplace_back([&job] { job.work(); });
    job.supervise(start);
    for (auto& w : workers) w.join();
    if (job.error()) std::rethrow_exception(job.error());
    return results;
}

}  // namespace normgen::explore
