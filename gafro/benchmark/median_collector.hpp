// The reporter the benchmarks print their ratio tables with: each benchmark's time as it prints it.
#pragma once

#include <algorithm>
#include <benchmark/benchmark.h>
#include <map>
#include <string>
#include <vector>

namespace gafro_benchmark
{
    /// Google Benchmark's console output, and the CPU time per iteration (ns) of each benchmark by its name; with
    /// --benchmark_repetitions the "min" statistic where the benchmark computes one (addMinimum), else the median of
    /// the repetitions, never the mean or the deviation.
    class MedianCollector : public benchmark::ConsoleReporter
    {
      public:
        std::map<std::string, double> nanoseconds;

        void ReportRuns(const std::vector<Run> &runs) override
        {
            for (const Run &run : runs)
            {
                const std::string &name = run.run_name.function_name;
                if (run.run_type == Run::RT_Aggregate)
                {
                    if (run.aggregate_name == "min")
                    {
                        minimum_[name] = true;
                    }
                    else if (run.aggregate_name != "median" || minimum_[name])
                    {
                        continue;
                    }
                }
                nanoseconds[name] = run.GetAdjustedCPUTime();
            }
            ConsoleReporter::ReportRuns(runs);
        }

      private:
        std::map<std::string, bool> minimum_;
    };

    /// Adds the smallest repetition as the statistic "min" (BENCHMARK(f)->Apply(addMinimum)): on a machine shared with
    /// other work (a virtual machine, a core whose sibling is busy) the code's own time, which interference only
    /// lengthens.
    inline void addMinimum(benchmark::internal::Benchmark *b)
    {
        b->ComputeStatistics("min", [](const std::vector<double> &v) { return *std::min_element(v.begin(), v.end()); });
    }
}  // namespace gafro_benchmark
