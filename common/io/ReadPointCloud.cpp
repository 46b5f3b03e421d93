#include "io/ReadPointCloud.hpp"

#include "io/DelimitedTextReader.hpp"
#include "io/PcdReader.hpp"
#include "io/PlyReader.hpp"
#include "io/UosReader.hpp"
#include "io/VtkReader.hpp"
#include "io/detail/TextParsing.hpp"

namespace ariadne::io {

CloudReadResult ReadPointCloud(const std::filesystem::path& path, const ReaderConfig& config) {
    const std::string ext = detail::ToLower(path.extension().string());
    if (ext == ".ply") return ReadPly(path, config);
    if (ext == ".pcd") return ReadPcd(path, config);
    if (ext == ".vtk") return ReadVtk(path, config);
    if (ext == ".csv") return ReadCsv(path, config);
    if (ext == ".xyz" || ext == ".txt") return ReadXyz(path, config);
    if (ext == ".3d") {
        UosScan scan = ReadUosScan(path, config);
        CloudReadResult result;
        result.cloud = std::move(scan.cloud_scan);
        result.stats = scan.stats;
        result.error = std::move(scan.error);
        return result;
    }
    CloudReadResult result;
    result.error = detail::InFile(path, "unknown point cloud extension '" + ext +
                                            "' (known: .ply .pcd .vtk .csv .xyz .txt .3d)");
    return result;
}

}  // namespace ariadne::io
