#pragma once

#include <cstdint>
#include <string>

#include "dds/Decoded.hpp"
#include "geometry/Scan3D.hpp"
#include "idl/AriadneScan.h"

namespace ariadne::conversions {

/// A scan with what the wire adds to geometry::Scan3D: which request it answers, which sensor.
struct ScanMessage {
    geometry::Scan3D scan;
    std::uint64_t request_id = 0;  ///< the ScanRequest served, 0 for unsolicited scans
    std::string sensor_id;         ///< e.g. "ariadne/scanner"
};

/// The largest grid accepted from the wire (cells), far above 721 x 256: a bound so that a
/// corrupt geometry cannot make the receiver allocate gigabytes.
inline constexpr std::int64_t kMaxScanCells = 4'000'000;

/// geometry::ScannerGeometry <-> idl::ScannerGeometry (field by field, exact).
idl::ScannerGeometry ToIdl(const geometry::ScannerGeometry& geometry);
geometry::ScannerGeometry FromIdl(const idl::ScannerGeometry& geometry);

/// Scan -> wire. The scan should satisfy geometry::Validate (not checked here: the sender's job).
idl::Scan3D ToIdl(const ScanMessage& message);

/// Wire -> scan, validated: grid sizes against the geometry, x/y/z cell points all empty or all
/// full, valid flags 0/1, and geometry::Validate (NaN where a valid cell needs a value, ...).
/// A sample that fails gets the reasons, joined by "; ", prefixed with its sequence number.
dds::Decoded<ScanMessage> FromIdl(const idl::Scan3D& sample);

/// A scan request: resolution the scanner supports (181/361/721 x 128/256), id != 0.
dds::Decoded<idl::ScanRequest> Validated(const idl::ScanRequest& request);

}  // namespace ariadne::conversions
