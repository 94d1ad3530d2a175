// SHA-256 against the FIPS 180-4 examples (NIST's "SHA256.pdf" and the long-message test), and
// checksummed JSON: a record's checksum survives writing and parsing, and any change is caught.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/checksum.hpp"
#include "formbench/core/sha256.hpp"

using namespace formbench;

TEST_CASE("SHA-256 gives the FIPS 180-4 digests", "[core][checksum]") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu") ==
        "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  const std::string million(1000000, 'a');
  CHECK(sha256_hex(million) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Fed in pieces that straddle the 64-byte blocks, the digest is the same.
  Sha256 h;
  for (std::size_t i = 0; i < million.size(); i += 37) h.update(std::string_view(million).substr(i, 37));
  const auto d = h.digest();
  CHECK(d[0] == 0xcd);
  CHECK(d[31] == 0xd0);
  // Lengths around the padding boundary (55, 56, 63, 64 bytes) against digests computed by sha256sum.
  CHECK(sha256_hex(std::string(55, 'a')) == "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  CHECK(sha256_hex(std::string(56, 'a')) == "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  CHECK(sha256_hex(std::string(63, 'a')) == "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34");
  CHECK(sha256_hex(std::string(64, 'a')) == "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST_CASE("checksummed JSON: written, parsed back and checked, every change is caught", "[core][checksum]") {
  nlohmann::json record = {{"id", "env1__FS__all__t0"},
                           {"means", {{"protection", 0.1 + 0.2}, {"obstacle", 1e-300}, {"violation", 0.0}}},
                           {"seed", 18446744073709551615ULL},
                           {"trial", -3},
                           {"final_poses", {{0.5519605699043237, -2.351566789782114}}},
                           {"name", "Ünïcode \"quoted\"\n"}};
  const nlohmann::json sealed = with_checksum(record);
  REQUIRE(sealed.at(kChecksumField).get<std::string>().rfind("sha256:", 0) == 0);
  CHECK(sealed.at(kChecksumField).get<std::string>().size() == 7 + 64);
  CHECK(with_checksum(sealed) == sealed);  // sealing again replaces the field with the same value

  // The layouts formbench writes (run records indented by 1, cache entries compact) all check.
  for (const int indent : {-1, 1, 4}) {
    const CheckedJson read = check_json_text(sealed.dump(indent) + "\n");
    INFO(indent);
    CHECK(read.state == CheckedJson::State::kValid);
    CHECK(read.usable());
    CHECK(read.value == sealed);
  }
  // One digit changed, a field added or removed, the checksum itself edited: all caught.
  std::string text = sealed.dump(1);
  const auto at = text.find("0.30000000000000004");
  REQUIRE(at != std::string::npos);
  text[at + 3] = '1';
  CHECK(check_json_text(text).state == CheckedJson::State::kMismatch);
  nlohmann::json added = sealed;
  added["extra"] = 1;
  CHECK(check_json_text(added.dump()).state == CheckedJson::State::kMismatch);
  nlohmann::json removed = sealed;
  removed.erase("trial");
  CHECK(check_json_text(removed.dump()).state == CheckedJson::State::kMismatch);
  nlohmann::json bad_sum = sealed;
  bad_sum[kChecksumField] = "sha256:" + std::string(64, '0');
  CHECK(check_json_text(bad_sum.dump()).state == CheckedJson::State::kMismatch);
  bad_sum[kChecksumField] = 7;
  CHECK(check_json_text(bad_sum.dump()).state == CheckedJson::State::kMismatch);
  CHECK(check_json_text(bad_sum.dump()).damaged());
  // Whitespace is not content: a record re-indented by hand still checks.
  CHECK(check_json_text(sealed.dump(2)).state == CheckedJson::State::kValid);

  // Older files without the field are told apart from damaged ones; text that is not an object too.
  CHECK(check_json_text(record.dump()).state == CheckedJson::State::kUnchecked);
  CHECK(check_json_text(record.dump()).usable());
  CHECK(check_json_text(sealed.dump().substr(0, 40)).state == CheckedJson::State::kUnparsable);
  CHECK(check_json_text("[1, 2]").state == CheckedJson::State::kUnparsable);
  CHECK(check_json_text("").state == CheckedJson::State::kUnparsable);

  const auto dir = std::filesystem::temp_directory_path() / ("formbench-checksum-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "r.json", sealed.dump(1) + "\n");
  CHECK(read_checked_json(dir / "r.json").state == CheckedJson::State::kValid);
  CHECK(read_checked_json(dir / "r.json").text == sealed.dump(1) + "\n");
  CHECK(read_checked_json(dir / "absent.json").state == CheckedJson::State::kMissing);
  std::filesystem::remove_all(dir);
}
