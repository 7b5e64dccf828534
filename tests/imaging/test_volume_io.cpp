// Volume file formats: write -> read gives the same volume; broken files give errors naming the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/volume_io.hpp"

namespace sonoservo::imaging {
namespace {

namespace fs = std::filesystem;

class VolumeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sonoservo_volume_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static Volume randomVolume(VoxelType type) {
    Vector6d pose;
    pose << 0.01, -0.02, 0.03, 0.3, -0.5, 0.8;  // a rotation that is not symmetric: catches transposes
    Volume v(Eigen::Vector3i(7, 5, 3), Eigen::Vector3d(1e-4, 2e-4, 3e-4), Pose::fromVector(pose));
    std::mt19937 rng(42);
    const double max_value = type == VoxelType::UInt8 ? 255 : type == VoxelType::UInt16 ? 65535 : 1e6;
    std::uniform_real_distribution<double> dist(0.0, max_value);
    for (auto& x : v.data())
      x = type == VoxelType::Float32 ? static_cast<float>(dist(rng) - 5e5) : std::floor(dist(rng));
    v.storedType = type;
    return v;
  }

  static void expectSame(const Volume& a, const Volume& b) {
    EXPECT_EQ(a.size(), b.size());
    EXPECT_TRUE(a.spacing().isApprox(b.spacing(), 1e-12));
    EXPECT_TRUE(a.worldTVolume().rotation.isApprox(b.worldTVolume().rotation, 1e-12));
    EXPECT_TRUE(a.worldTVolume().translation.isApprox(b.worldTVolume().translation, 1e-12));
    EXPECT_EQ(a.storedType, b.storedType);
    ASSERT_EQ(a.data().size(), b.data().size());
    for (std::size_t i = 0; i < a.data().size(); ++i) ASSERT_EQ(a.data()[i], b.data()[i]) << "voxel " << i;
  }

  void writeText(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }

  fs::path dir_;
};

TEST_F(VolumeFiles, RoundTripsEveryFormatAndType) {
  for (VoxelType type : {VoxelType::UInt8, VoxelType::UInt16, VoxelType::Float32}) {
    const Volume original = randomVolume(type);
    for (const std::string name : {"v.mha", "v.mhd", "v.nrrd", "v.nhdr"}) {
      SCOPED_TRACE(name + " " + toString(type));
      saveVolume(original, path(name));
      expectSame(original, loadVolume(path(name)));
    }
    VolumeFileOptions gz;
    gz.gzip = true;
    saveVolume(original, path("gz.nrrd"), gz);
    expectSame(original, loadVolume(path("gz.nrrd")));
  }
}

TEST_F(VolumeFiles, VoxelWorldPositionFollowsItkConvention) {
  // Voxel (i,j,k) sits at origin + D diag(spacing) (i,j,k), file lengths in mm.
  writeText("axes.mha",
            "ObjectType = Image\nNDims = 3\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 10 20 30\n"
            "ElementSpacing = 0.5 0.25 2\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
                std::string(8, '\x01'));
  const Volume v = loadVolume(path("axes.mha"));
  // Axis 0 points along world +Y, axis 1 along world -X.
  const Eigen::Vector3d p = v.voxelToWorld(Eigen::Vector3d(1, 1, 1));
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0.010 - 0.00025, 0.020 + 0.0005, 0.030 + 0.002), 1e-12)) << p.transpose();
}

TEST_F(VolumeFiles, ReadsBigEndianNrrd) {
  std::string data = {'\x01', '\x02', '\x00', '\x03'};  // two ushorts: 0x0102, 0x0003
  writeText("be.nrrd", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 1 1\nendian: big\nencoding: raw\n\n" + data);
  const Volume v = loadVolume(path("be.nrrd"));
  EXPECT_EQ(v.at(0, 0, 0), 258.0F);
  EXPECT_EQ(v.at(1, 0, 0), 3.0F);
}

void expectFormatError(const std::string& file, const std::string& fragment) {
  try {
    loadVolume(file);
    ADD_FAILURE() << "no error for " << file;
  } catch (const VolumeFormatError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

const std::string kMetaHeader =
    "ObjectType = Image\nNDims = 3\nElementSpacing = 1 1 1\nDimSize = 2 2 2\nElementType = MET_UCHAR\n";

TEST_F(VolumeFiles, TruncatedDataIsReported) {
  writeText("short.mha", kMetaHeader + "ElementDataFile = LOCAL\n" + std::string(5, 'x'));
  expectFormatError(path("short.mha"), "truncated");
  writeText("short.nrrd",
            "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n" + std::string(31, 'x'));
  expectFormatError(path("short.nrrd"), "truncated");
  const Volume v = randomVolume(VoxelType::UInt16);
  VolumeFileOptions gz;
  gz.gzip = true;
  saveVolume(v, path("cut.nrrd"), gz);
  fs::resize_file(path("cut.nrrd"), fs::file_size(path("cut.nrrd")) - 10);
  expectFormatError(path("cut.nrrd"), "gzip");
  saveVolume(v, path("raw.mhd"));
  fs::resize_file(path("raw.raw"), 11);
  expectFormatError(path("raw.mhd"), "truncated");
}

TEST_F(VolumeFiles, WrongDimensionsAreReported) {
  writeText("long.mha", kMetaHeader + "ElementDataFile = LOCAL\n" + std::string(9, 'x'));
  expectFormatError(path("long.mha"), "wrong dimensions");
  writeText("dims2.mha",
            "NDims = 2\nDimSize = 2 2\nElementSpacing = 1 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  expectFormatError(path("dims2.mha"), "NDims");
  writeText("zero.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 0 2\nencoding: raw\n\n");
  expectFormatError(path("zero.nrrd"), "sizes");
  writeText("twodims.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2\nencoding: raw\n\n");
  expectFormatError(path("twodims.nrrd"), "sizes");
}

TEST_F(VolumeFiles, BadHeadersAreReported) {
  writeText("nodims.mha", "NDims = 3\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  expectFormatError(path("nodims.mha"), "DimSize");
  writeText("garbage.mha", "this is not a header\n");
  expectFormatError(path("garbage.mha"), "header");
  writeText("type.mha",
            "NDims = 3\nDimSize = 1 1 1\nElementSpacing = 1 1 1\nElementType = MET_DOUBLE\nElementDataFile = LOCAL\n");
  expectFormatError(path("type.mha"), "MET_DOUBLE");
  writeText("skew.mha",
            kMetaHeader + "TransformMatrix = 1 0 0 1 1 0 0 0 1\nElementDataFile = LOCAL\n" + std::string(8, 'x'));
  expectFormatError(path("skew.mha"), "rotation");
  writeText(
      "nan.mha",
      "NDims = 3\nDimSize = 1 1 1\nElementSpacing = 1 nan 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nx");
  expectFormatError(path("nan.mha"), "ElementSpacing");
  writeText("magic.nrrd", "NRRX0004\n");
  expectFormatError(path("magic.nrrd"), "magic");
  writeText("enc.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: bzip2\n\nx");
  expectFormatError(path("enc.nrrd"), "bzip2");
  writeText("notype.nrrd", "NRRD0004\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\nx");
  expectFormatError(path("notype.nrrd"), "type");
  expectFormatError(path("missing.nrrd"), "cannot open");
  expectFormatError(path("volume.vtk"), "extension");
}

TEST_F(VolumeFiles, ValuesThatDoNotFitTheTypeAreNotSavedSilently) {
  Volume v(Eigen::Vector3i(2, 1, 1), Eigen::Vector3d::Constant(1e-3));
  v.data() = {12.0F, 300.0F};
  v.storedType = VoxelType::UInt8;
  EXPECT_THROW(saveVolume(v, path("big.mha")), VolumeFormatError);
  v.data() = {12.0F, std::nanf("")};
  v.storedType = VoxelType::Float32;
  EXPECT_THROW(saveVolume(v, path("nan.nrrd")), VolumeFormatError);
}

}  // namespace
}  // namespace sonoservo::imaging
