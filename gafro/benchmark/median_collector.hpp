// The reporter the benchmarks print their ratio tables with: each benchmark's time as it prints it.
#pragma once

#include <benchmark/benchmark.h>
#include <map>
#include <string>
#include <vector>

namespace gafro_benchmark
{
    /// Google Benchmark's console output, and the CPU time per iteration (ns) of each benchmark by its name; with
    /// --benchmark_repetitions the median of the repetitions, not the mean or the deviation.
    class MedianCollector : public benchmark::ConsoleReporter
    {
      public:
        std::map<std::string, double> nanoseconds;

        void ReportRuns(const std::vector<Run> &runs) override
        {
            for (const Run &run : runs)
            {
                if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median")
                {
                    continue;
                }
                nanoseconds[run.run_name.function_name] = run.GetAdjustedCPUTime();
            }
            ConsoleReporter::ReportRuns(runs);
        }
    };
}  // namespace gafro_benchmark
