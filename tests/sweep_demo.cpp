// sweep_demo: the demonstration sweep (SweepDemo.h) as a program, for the
// shard tests (separate processes, a local Slurm job array) and the sweep
// measurement.
//
//   sweep_demo run OUT.json [--cases K] [--threads T] [--shard i/N] [--quiet]
//        runs the sweep (or shard i of N; without --shard, the shard of a
//        Slurm array task's environment, else all of it) and writes OUT.json
//        (and OUT.csv beside it)
//   sweep_demo merge OUT.json SHARD.json...    merges shard files
//   sweep_demo compare A.json B.json           exit 0 if the records are equal
//        (index, name, inputs, status, message, values bit for bit; wall
//        times aside), 1 with the first difference otherwise
#include "SweepDemo.h"

#include <cstring>
#include <iostream>

using namespace flexbeam;

namespace {

int compare(const SweepResults& a, const SweepResults& b) {
    std::string why;
    if (a.sweep != b.sweep || a.caseDigest != b.caseDigest || a.totalCases != b.totalCases)
        why = "the sweeps";
    else if (test::sameRecords(a, b, &why)) {
        std::cout << "equal: " << a.records.size() << " records, bit for bit\n";
        return 0;
    }
    std::cout << "differ: " << why << "\n";
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    try {
        if (argc >= 3 && std::strcmp(argv[1], "run") == 0) {
            const std::string out = argv[2];
            int cases = 11;
            SweepOptions o;
            o.threads = 1;
            for (int i = 3; i < argc; ++i) {
                if (std::strcmp(argv[i], "--cases") == 0 && i + 1 < argc)
                    cases = std::atoi(argv[++i]);
                else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc)
                    o.threads = unsigned(std::atoi(argv[++i]));
                else if (std::strcmp(argv[i], "--quiet") == 0)
                    o.quiet = true;
                else if (std::strcmp(argv[i], "--shard") == 0 && i + 1 < argc)
                    ++i; // read by SweepShard::fromCommandLine
                else {
                    std::cerr << "sweep_demo: unknown argument " << argv[i] << "\n";
                    return 2;
                }
            }
            o.shard = SweepShard::fromCommandLine(argc, argv);
            o.progressInterval = 1.0;
            const Sweep sweep("demo", test::demoCases(cases, true));
            const SweepResults r = sweep.run(test::runDemoCase, o);
            r.writeJson(out);
            const std::string csv =
                out.size() > 5 && out.substr(out.size() - 5) == ".json"
                    ? out.substr(0, out.size() - 5) + ".csv"
                    : out + ".csv";
            r.writeCsv(csv);
            std::cout << "sweep_demo: shard " << r.shard.text() << ": " << r.records.size()
                      << " cases, " << r.completed() << " completed, " << r.failed()
                      << " failed, " << r.wallSeconds << " s -> " << out << "\n";
            return 0;
        }
        if (argc >= 4 && std::strcmp(argv[1], "merge") == 0) {
            const std::vector<std::string> files(argv + 3, argv + argc);
            const SweepResults m = Sweep::merge(files);
            m.writeJson(argv[2]);
            std::cout << "sweep_demo: merged " << m.mergedShards << " shards, "
                      << m.records.size() << " cases -> " << argv[2] << "\n";
            return 0;
        }
        if (argc == 4 && std::strcmp(argv[1], "compare") == 0)
            return compare(SweepResults::readJson(argv[2]), SweepResults::readJson(argv[3]));
        std::cerr << "usage: sweep_demo run OUT.json [--cases K] [--threads T] [--shard i/N] "
                     "[--quiet] | merge OUT.json SHARD.json... | compare A.json B.json\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "sweep_demo: " << e.what() << "\n";
        return 3;
    }
}
