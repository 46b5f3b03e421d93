// The in-process part of a scan's way: conversion to IDL, CDR serialisation (what write()
// does), deserialisation (what take() does), conversion back with validation.
#include <benchmark/benchmark.h>
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <cstring>

#include "conversions/ScanConversions.hpp"
#include "dds/Participant.hpp"

namespace ariadne {
namespace {

conversions::ScanMessage MakeScan(int points) {
    geometry::ScannerGeometry g;
    g.points_per_slice = points;
    g.slices = 256;
    conversions::ScanMessage m{geometry::MakeEmptyScan(g), 1, "bench"};
    for (std::size_t i = 0; i < m.scan.CellCount(); ++i) {
        m.scan.valid[i] = i % 7 != 0;
        m.scan.range_m[i] = 1.0f + static_cast<float>(i % 1000) * 0.01f;
        m.scan.reflectance[i] = 0.5f;
    }
    return m;
}

void BM_ToIdl(benchmark::State& state) {
    const auto m = MakeScan(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(conversions::ToIdl(m));
}

void BM_FromIdl(benchmark::State& state) {
    const idl::Scan3D wire = conversions::ToIdl(MakeScan(static_cast<int>(state.range(0))));
    for (auto _ : state) benchmark::DoNotOptimize(conversions::FromIdl(wire));
}

void BM_CdrRoundTrip(benchmark::State& state) {
    const idl::Scan3D wire = conversions::ToIdl(MakeScan(static_cast<int>(state.range(0))));
    std::vector<char> buffer(idl::Scan3D::getCdrSerializedSize(wire) + 64);
    for (auto _ : state) {
        eprosima::fastcdr::FastBuffer fb(buffer.data(), buffer.size());
        eprosima::fastcdr::Cdr out(fb);
        wire.serialize(out);
        eprosima::fastcdr::Cdr in(fb);
        idl::Scan3D back;
        back.deserialize(in);
        benchmark::DoNotOptimize(back);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * buffer.size()));
}

BENCHMARK(BM_ToIdl)->Arg(181)->Arg(721)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FromIdl)->Arg(181)->Arg(721)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CdrRoundTrip)->Arg(181)->Arg(721)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ariadne

// As the components run (the DDS layer tunes glibc's allocator when it creates a participant),
// unless --untuned-allocator asks for glibc's defaults.
int main(int argc, char** argv) {
    bool tune = true;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--untuned-allocator") == 0) {
            tune = false;
        } else {
            args.push_back(argv[i]);
        }
    }
    if (tune) ariadne::dds::ConfigureAllocatorForLargeSamples();
    int n = static_cast<int>(args.size());
    benchmark::Initialize(&n, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
