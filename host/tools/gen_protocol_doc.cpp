// Writes the tables of docs/protocol.md's "Application parameter blocks"
// from the codec's item tables (firmware/proto/configure_items.hpp,
// trajectory_items.hpp), so the documented layouts are the encoded ones.
// `make protocol-doc` splices the output into the page between its markers;
// tests/tools/check_protocol_doc.sh fails when the page is out of date.
#include <cstdio>
#include <string>

#include "proto/configure_items.hpp"
#include "proto/trajectory_items.hpp"

namespace {

using tauq::proto::FieldSpec;
using tauq::proto::Rep;

// Collects "name: count × representation unit" per field.
class Describer {
public:
    std::string text;
    void one(const FieldSpec& f, const int32_t&) { add(f, ""); }
    void three(const FieldSpec& f, const int32_t (&)[3]) { add(f, "3 × "); }
    void joints(const FieldSpec& f, const int32_t (&)[tauq::proto::kMaxJoints]) { add(f, "N × "); }
    void three_or_six(const FieldSpec& f, const int32_t (&)[6], const uint8_t&) { add(f, "3 or 6 × "); }

private:
    void add(const FieldSpec& f, const char* count) {
        if (!text.empty()) text += "; ";
        text += "`" + std::string(f.name) + "` " + count + (f.rep == Rep::kQ16 ? "Q16.16 " : f.rep == Rep::kQ20 ? "Q11.20 " : "int ") + f.unit;
    }
};

std::string cell(std::string s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

template <class List>
void table(const char* title) {
    std::printf("| %s kind | name | values, in wire order | meaning |\n|---|---|---|---|\n", title);
    tauq::proto::for_each_item<List>([](auto item) {
        Describer d;
        item.fields(d);
        std::printf("| %u | %s | [%s] | %s |\n", static_cast<unsigned>(decltype(item)::kKind), decltype(item)::kName,
                    cell(d.text).c_str(), cell(decltype(item)::kDoc).c_str());
    });
}

}  // namespace

int main() {
    table<tauq::proto::config::ConfigureItems>("CONFIGURE");
    std::printf("\n");
    table<tauq::proto::trajectory::TrajectoryItems>("TRAJECTORY");
    return 0;
}
