// libFuzzer harness for the wire-protocol receive path (COBS decoder, frame
// check, payload parse): the input is a raw byte stream as a link would carry
// it. Aborts if tests/support/proto_stream_check.hpp finds a violation (a
// write past the receive buffer, or an accepted frame that re-encodes
// differently). Build, with clang:
//   clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -Ifirmware -Ihal/include -Itests
//     tests/fuzz/fuzz_frame.cpp firmware/proto/{cobs,frame,messages}.cpp -o fuzz_frame
// (one command line), then: ./fuzz_frame -max_total_time=60 CORPUS_DIR tests/fuzz/corpus/frame
// Without libFuzzer, -DTAUQ_FUZZ_MAIN adds a main() that runs each file
// named on the command line once (to replay a corpus or a crash).
#include <cstdio>
#include <cstdlib>

#include "support/proto_stream_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    tauq::test::StreamStats stats;
    const char* why = tauq::test::check_stream(data, size, &stats);
    if (why) {
        std::fprintf(stderr, "fuzz_frame: %s\n", why);
        std::abort();
    }
    // Also with a closing delimiter, so a trailing half frame is decoded too.
    static uint8_t buf[1 << 16];
    if (size < sizeof buf) {
        for (std::size_t i = 0; i < size; ++i) buf[i] = data[i];
        buf[size] = 0;
        why = tauq::test::check_stream(buf, size + 1, &stats);
        if (why) {
            std::fprintf(stderr, "fuzz_frame: %s\n", why);
            std::abort();
        }
    }
    return 0;
}

#ifdef TAUQ_FUZZ_MAIN
int main(int argc, char** argv) {
    static uint8_t data[1 << 16];
    tauq::test::StreamStats stats;
    for (int a = 1; a < argc; ++a) {
        std::FILE* f = std::fopen(argv[a], "rb");
        if (!f) {
            std::fprintf(stderr, "fuzz_frame: cannot open %s\n", argv[a]);
            return 2;
        }
        const std::size_t n = std::fread(data, 1, sizeof data, f);
        std::fclose(f);
        LLVMFuzzerTestOneInput(data, n);
        tauq::test::check_stream(data, n, &stats);
    }
    std::printf("fuzz_frame: %d input(s) ok, %lu of %lu frames accepted\n", argc - 1, stats.accepted, stats.frames);
    return 0;
}
#endif
