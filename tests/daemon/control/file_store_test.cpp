// FileStore: the models folder behind files.* and job.start's `file`.
#include "daemon/control/file_store.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "daemon/control/base64.hpp"

namespace lamina::control {
namespace {

namespace fs = std::filesystem;

class FileStoreTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("lamina-files-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "models");
        store_ = std::make_unique<FileStore>((root_ / "models").string());
    }
    void TearDown() override { fs::remove_all(root_); }

    int code_of(const std::function<void()>& f) {
        try {
            f();
        } catch (const rpc::RpcError& e) {
            return e.code();
        }
        return 0;
    }

    fs::path root_;
    std::unique_ptr<FileStore> store_;
};

TEST_F(FileStoreTest, AChunkedUploadAppearsOnlyOnTheFinalChunk) {
    store_->upload("part.json", 0, encode_base64("{\"a\":"), false);
    EXPECT_TRUE(store_->list().empty()) << "an unfinished upload is not listed";
    EXPECT_FALSE(fs::exists(root_ / "models" / "part.json"));
    auto result = store_->upload("part.json", 5, encode_base64("1}"), true);
    EXPECT_EQ(result.at("stored"), 7);
    ASSERT_EQ(store_->list().size(), 1u);
    EXPECT_EQ(store_->list()[0].at("name"), "part.json");
    EXPECT_EQ(store_->list()[0].at("size"), 7);
    std::ifstream in(root_ / "models" / "part.json");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(text, "{\"a\":1}");
}

TEST_F(FileStoreTest, PathTraversalIsForbidden) {
    for (std::string name : {"../evil.json", "a/b.json", "..", ".hidden", "..\\x", "/etc/passwd"})
        EXPECT_EQ(code_of([&] { store_->upload(name, 0, encode_base64("x"), true); }), rpc::forbidden) << name;
    EXPECT_EQ(code_of([&] { store_->resolve_existing("../../etc/passwd"); }), rpc::forbidden);
    EXPECT_FALSE(fs::exists(root_ / "evil.json"));
}

TEST_F(FileStoreTest, ASymlinkLeadingOutsideIsForbidden) {
    std::ofstream(root_ / "secret.json") << "{}";
    fs::create_symlink(root_ / "secret.json", root_ / "models" / "link.json");
    EXPECT_EQ(code_of([&] { store_->resolve_existing("link.json"); }), rpc::forbidden);
}

TEST_F(FileStoreTest, MissingFilesAreNotFound) {
    EXPECT_EQ(code_of([&] { store_->resolve_existing("nothing.json"); }), rpc::not_found);
    EXPECT_EQ(code_of([&] { store_->remove("nothing.json"); }), rpc::not_found);
}

TEST_F(FileStoreTest, BadChunksAreRefusedWithTheRightCode) {
    EXPECT_EQ(code_of([&] { store_->upload("a.json", 0, "not base64!", false); }), rpc::invalid_params);
    store_->upload("a.json", 0, encode_base64("abc"), false);
    EXPECT_EQ(code_of([&] { store_->upload("a.json", 10, encode_base64("d"), false); }), rpc::invalid_params);
    std::string too_big = encode_base64(std::string(FileStore::max_chunk_bytes + 1, 'x'));
    EXPECT_EQ(code_of([&] { store_->upload("a.json", 3, too_big, false); }), rpc::too_large);
}

TEST_F(FileStoreTest, DeleteRemovesTheFile) {
    store_->upload("gone.json", 0, encode_base64("{}"), true);
    store_->remove("gone.json");
    EXPECT_TRUE(store_->list().empty());
}

TEST(Base64, RoundTripsEveryLengthAndRejectsMalformedText) {
    std::string bytes;
    for (int i = 0; i < 40; ++i) {
        EXPECT_EQ(decode_base64(encode_base64(bytes)), bytes);
        bytes += static_cast<char>(i * 37);
    }
    EXPECT_EQ(encode_base64("Man"), "TWFu");
    EXPECT_EQ(encode_base64("Ma"), "TWE=");
    EXPECT_FALSE(decode_base64("TWE").has_value());
    EXPECT_FALSE(decode_base64("T=Fu").has_value());
    EXPECT_FALSE(decode_base64("TW!u").has_value());
}

}  // namespace
}  // namespace lamina::control
