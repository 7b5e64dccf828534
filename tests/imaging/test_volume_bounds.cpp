// Volume files with sizes from outside (issue 11): overflowing or huge dimensions, data that does
// not match them, gzip bombs, bad spacing and NaN fields get a VolumeFormatError naming the
// problem before anything large is allocated (peak RSS checked), never a volume whose size and
// data disagree.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/volume_io.hpp"

namespace sonoservo::imaging {
namespace {

namespace fs = std::filesystem;

/// Peak resident set of this process, bytes (Linux reports KiB).
std::size_t peakRss() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

std::string zlibCompress(const std::string& plain) {
  uLongf size = compressBound(plain.size());
  std::string out(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(plain.data()),
                      plain.size(), 9),
            Z_OK);
  out.resize(size);
  return out;
}

std::string metaHeader(const std::string& dims, const std::string& extra = "") {
  return "ObjectType = Image\nNDims = 3\nDimSize = " + dims + "\nElementSpacing = 1 1 1\n" + extra +
         "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
}
std::string nrrdHeader(const std::string& sizes, const std::string& extra = "", const std::string& encoding = "raw") {
  return "NRRD0004\ntype: uchar\ndimension: 3\nsizes: " + sizes + "\n" + extra + "encoding: " + encoding + "\n\n";
}

/// Parses `file` (MetaImage if `meta`), expects a VolumeFormatError containing `needle`, and that
/// the peak RSS grew by less than 64 MiB meanwhile.
void expectBoundedError(bool meta, const std::string& file, const std::string& needle) {
  const std::size_t before = peakRss();
  try {
    if (meta)
      parseMetaImage(file, "test.mha");
    else
      parseNrrd(file, "test.nrrd");
    ADD_FAILURE() << "no error for a file expected to fail with '" << needle << "'";
  } catch (const VolumeFormatError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_LT(peakRss() - before, std::size_t{64} << 20) << "allocated before refusing: " << needle;
}

TEST(VolumeBounds, DimSizeWhoseProductOverflowsIsRefused) {
  // 769546 * 494770 * 48448661 wraps size_t to 4 * something: it loaded as a 4-voxel volume.
  const std::string four(4, '\x7f');
  expectBoundedError(true, metaHeader("769546 494770 48448661") + four, "exceed the limit");
  expectBoundedError(false, nrrdHeader("769546 494770 48448661") + four, "exceed the limit");
}

TEST(VolumeBounds, DataShorterThanTheDimensionsIsRefusedBeforeAllocating) {
  expectBoundedError(true, metaHeader("600 600 600") + "xx", "truncated");
  expectBoundedError(false, nrrdHeader("600 600 600") + "xx", "truncated");
  // The largest allowed volume with no data: refused from the sizes alone.
  expectBoundedError(false, nrrdHeader("1024 1024 512"), "truncated");
}

TEST(VolumeBounds, HugeDimensionsAreRefused) {
  expectBoundedError(true, metaHeader("1024 1024 1024") + "x", "exceed the limit");  // 2^30 > 2^29
  expectBoundedError(true, metaHeader("2147483648 1 1") + "x", "DimSize");           // beyond int
  expectBoundedError(true, metaHeader("1e300 1 1") + "x", "DimSize");
  expectBoundedError(false, nrrdHeader("1e30 1 1") + "x", "sizes");
}

TEST(VolumeBounds, NegativeZeroAndFractionalSizesAreRefused) {
  for (const std::string dims : {"-1 2 2", "0 2 2", "2.5 2 2", "2 2", "2 2 2 2", "nan 2 2", "inf 2 2"}) {
    expectBoundedError(true, metaHeader(dims) + "xxxxxxxx", "DimSize");
    expectBoundedError(false, nrrdHeader(dims) + "xxxxxxxx", "sizes");
  }
}

TEST(VolumeBounds, GzipBombsStopAtTheAnnouncedSize) {
  // 64 MiB of zeros compress to ~65 KB; the header announces 64 bytes.
  const std::string bomb = zlibCompress(std::string(std::size_t{64} << 20, '\0'));
  ASSERT_LT(bomb.size(), 100'000u);
  expectBoundedError(true, metaHeader("4 4 4", "CompressedData = True\n") + bomb, "inflates to more than");
  expectBoundedError(false, nrrdHeader("4 4 4", "", "gzip") + bomb, "inflates to more than");
}

TEST(VolumeBounds, GzipTooShortForTheSizeIsRefusedBeforeInflating) {
  const std::string tiny = zlibCompress(std::string(64, '\0'));
  expectBoundedError(false, nrrdHeader("800 800 800", "", "gzip") + tiny, "cannot hold");
  expectBoundedError(true, metaHeader("800 800 800", "CompressedData = True\n") + tiny, "cannot hold");
  // Plausible ratio but still short: inflated, then reported as truncated.
  expectBoundedError(false, nrrdHeader("8 8 8", "", "gzip") + tiny, "truncated");
  expectBoundedError(false, nrrdHeader("4 4 4", "", "gzip") + "not a gzip stream", "corrupt");
}

TEST(VolumeBounds, GzipOfExactlyTheAnnouncedSizeLoads) {
  const std::string data(4 * 4 * 4, '\x05');
  const Volume v = parseNrrd(nrrdHeader("4 4 4", "", "gzip") + zlibCompress(data), "ok.nrrd");
  EXPECT_EQ(v.size(), Eigen::Vector3i(4, 4, 4));
  EXPECT_EQ(v.at(3, 3, 3), 5.0F);
  const Volume m = parseMetaImage(metaHeader("4 4 4", "CompressedData = True\n") + zlibCompress(data), "ok.mha");
  EXPECT_EQ(m.voxelCount(), 64u);
}

TEST(VolumeBounds, BadSpacingIsRefused) {
  for (const std::string s : {"0 1 1", "-1 1 1", "1 nan 1", "1 1 inf", "1e-320 1 1", "1 1"}) {
    const std::string meta =
        "NDims = 3\nDimSize = 1 1 1\nElementSpacing = " + s + "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nx";
    expectBoundedError(true, meta, "pacing");
    expectBoundedError(false, nrrdHeader("1 1 1", "spacings: " + s + "\n") + "x", "pacing");
  }
  expectBoundedError(false, nrrdHeader("1 1 1", "space directions: (0,0,0) (0,1,0) (0,0,1)\n") + "x", "zero");
  expectBoundedError(false, nrrdHeader("1 1 1", "space directions: (1e308,1e308,0) (0,1,0) (0,0,1)\n") + "x",
                     "space directions");
}

TEST(VolumeBounds, NanFieldsAreRefused) {
  expectBoundedError(true, metaHeader("1 1 1", "Offset = 0 nan 0\n") + "x", "Offset");
  expectBoundedError(true, metaHeader("1 1 1", "TransformMatrix = 1 0 0 0 nan 0 0 0 1\n") + "x", "TransformMatrix");
  expectBoundedError(false, nrrdHeader("1 1 1", "space origin: (nan,0,0)\n") + "x", "space origin");
  expectBoundedError(false, nrrdHeader("1 1 1", "space directions: (1,0,0) (0,nan,0) (0,0,1)\n") + "x",
                     "space directions");
}

TEST(VolumeBounds, DetachedDataMustBeARegularFile) {
  // /dev/zero has no end: reading it whole would never stop.
  expectBoundedError(true,
                     "NDims = 3\nDimSize = 1 1 1\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\n"
                     "ElementDataFile = /dev/zero\n",
                     "not a regular file");
  expectBoundedError(false, nrrdHeader("1 1 1", "data file: /dev/zero\n"), "not a regular file");
  expectBoundedError(false, nrrdHeader("1 1 1", "data file: /\n"), "not a regular file");
}

TEST(VolumeBounds, VoxelCountIsCheckedWithoutOverflow) {
  EXPECT_EQ(checkedVoxelCount(Eigen::Vector3i(812, 812, 812)), 812u * 812u * 812u);
  EXPECT_EQ(checkedVoxelCount(Eigen::Vector3i(1 << 29, 1, 1)), kMaxVolumeVoxels);
  EXPECT_THROW(checkedVoxelCount(Eigen::Vector3i((1 << 29) + 1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(checkedVoxelCount(Eigen::Vector3i(1 << 30, 1 << 30, 1 << 30)), std::invalid_argument);
  EXPECT_THROW(checkedVoxelCount(Eigen::Vector3i(2, -1, 2)), std::invalid_argument);
  EXPECT_THROW(Volume(Eigen::Vector3i(1 << 20, 1 << 20, 4), Eigen::Vector3d::Ones()), std::invalid_argument);
}

TEST(VolumeBounds, FilesOnDiskGoThroughTheSameChecks) {
  const fs::path file = fs::temp_directory_path() / ("sonoservo_bounds_" + std::to_string(::getpid()) + ".mha");
  std::ofstream(file, std::ios::binary) << metaHeader("769546 494770 48448661") << std::string(4, 'x');
  EXPECT_THROW(loadVolume(file.string()), VolumeFormatError);
  fs::remove(file);
}

}  // namespace
}  // namespace sonoservo::imaging
