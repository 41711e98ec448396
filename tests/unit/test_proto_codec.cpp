// The command-payload codec (proto/param_codec.hpp): every CONFIGURE item
// and TRAJECTORY kind, for 1..7 joints, encodes to the value count of the
// layouts written out independently below (the wire format before the codec
// existed), decodes back value for value, and refuses one value more or less
// (kBadPayload); kind bytes are unique; unknown kinds answer kUnknownKind;
// two layouts are checked value by value at their documented offsets.
#include <cstring>
#include <set>
#include <vector>

#include "proto/configure_items.hpp"
#include "proto/trajectory_items.hpp"
#include "support/cmocka.hpp"

namespace {

using namespace tauq::proto;

// Fills every field with 1000·k + i (field k, value i) and lists the values.
class Filler {
public:
    explicit Filler(unsigned n) : n_(n) {}
    std::vector<int32_t> values;
    void one(const FieldSpec&, int32_t& v) { fill(&v, 1); }
    void three(const FieldSpec&, int32_t (&v)[3]) { fill(v, 3); }
    void joints(const FieldSpec&, int32_t (&v)[kMaxJoints]) { fill(v, n_); }
    void three_or_six(const FieldSpec&, int32_t (&v)[6], uint8_t& count) {
        count = 6;
        fill(v, 6);
    }

private:
    int32_t next(unsigned i) { return static_cast<int32_t>(1000 * field_ + i); }
    void fill(int32_t* v, unsigned k) {
        for (unsigned i = 0; i < k; ++i) v[i] = next(i), values.push_back(v[i]);
        ++field_;
    }
    unsigned n_, field_ = 1;
};
// Lists an item's values in wire order.
class Lister {
public:
    explicit Lister(unsigned n) : n_(n) {}
    std::vector<int32_t> values;
    void one(const FieldSpec&, const int32_t& v) { values.push_back(v); }
    void three(const FieldSpec&, const int32_t (&v)[3]) { values.insert(values.end(), v, v + 3); }
    void joints(const FieldSpec&, const int32_t (&v)[kMaxJoints]) { values.insert(values.end(), v, v + n_); }
    void three_or_six(const FieldSpec&, const int32_t (&v)[6], const uint8_t& count) {
        values.insert(values.end(), v, v + count);
    }

private:
    unsigned n_;
};

// The layouts as docs/protocol.md wrote them before the codec: values per kind for n joints.
int configure_count(unsigned kind, int n) {
    switch (kind) {
        case 1: case 2: case 3: case 4: case 5: case 6: case 7: case 8: case 9: case 10: return n;
        case 11: return 1 + 4 * n;  // friction (issue 24): on, viscous, coulomb, offset, band
        case 20: return n;
        case 21: return 2;
        case 22: return 1;
        case 30: case 31: return 6;  // (or 3: tested apart)
        case 32: return 1;
        case 33: return 3;
        case 34: return 1;
        case 35: return n;
        case 36: return 1;
        case 37: return 3;
        case 38: return 1;
        case 40: return 3;
        case 50: return n;
        case 51: return 1;
        case 52: return n;
        case 53: return 1;
        case 54: return 1;
        case 55: return n;
        case 56: return 1 + n;
        case 57: return n;
        case 58: return 1;
        case 59: return n;
        case 60: return 1;
        case 61: return 1;
        case 62: return n;  // stop_jerk (added after the codec)
        case 70: return 1;  // timing (added after the codec)
        default: return -1;
    }
}
int trajectory_count(unsigned kind, int n) {
    switch (kind) {
        case 1: return n;
        case 2: return 2 + 4 * n;
        case 3: return 4 * n;
        case 4: return 2 + 3 * n;
        case 5: return 2 + n;
        case 6: return 0;
        case 7: return 1;
        case 8: return 3;
        case 9: return 7;
        case 10: return 11;
        case 11: return 4 * n;  // joint_velocity (added after the codec)
        case 12: return 2 + n;      // Fourier begin (issue 24): period, L, q0
        case 13: return 1 + 2 * n;  // Fourier harmonic: l, a, b
        default: return -1;
    }
}

template <class List>
void round_trips(int (*count)(unsigned, int), unsigned expected_items) {
    std::set<unsigned> kinds;
    tauq::proto::for_each_item<List>([&](auto item) {
        using Item = decltype(item);
        assert_true(kinds.insert(Item::kKind).second);  // one struct per kind byte
        for (unsigned n = 1; n <= kMaxJoints; ++n) {
            Item a{};
            Filler f(n);
            a.fields(f);
            ParamBlock b{};
            assert_true(encode_item(a, n, &b));
            assert_int_equal(b.kind, Item::kKind);
            assert_int_equal(b.count, count(Item::kKind, static_cast<int>(n)));
            for (std::size_t i = 0; i < f.values.size(); ++i) assert_int_equal(b.values[i], f.values[i]);
            Item c{};
            assert_int_equal(static_cast<int>(decode_item(b, n, &c)), static_cast<int>(Error::kNone));
            Lister l(n);
            c.fields(l);
            assert_true(l.values == f.values);
            // One value more, one fewer: the shape is wrong.
            ParamBlock longer = b;
            longer.count = static_cast<uint8_t>(b.count + 1);
            assert_int_equal(static_cast<int>(decode_item(longer, n, &c)), static_cast<int>(Error::kBadPayload));
            if (b.count > 0 && !(b.count == 6 && (Item::kKind == 30 || Item::kKind == 31))) {
                ParamBlock shorter = b;
                shorter.count = static_cast<uint8_t>(b.count - 1);
                assert_int_equal(static_cast<int>(decode_item(shorter, n, &c)), static_cast<int>(Error::kBadPayload));
            }
        }
    });
    assert_int_equal(kinds.size(), expected_items);
}

void test_configure_items_round_trip(void**) { round_trips<config::ConfigureItems>(configure_count, 38); }
void test_trajectory_items_round_trip(void**) { round_trips<trajectory::TrajectoryItems>(trajectory_count, 13); }

// Task gains: 3 values (position) or 6; 4 or 5 are refused.
void test_task_gains_three_or_six(void**) {
    for (uint8_t count : {3, 4, 5, 6}) {
        ParamBlock b{};
        b.kind = config::TaskKp::kKind;
        b.count = count;
        for (int i = 0; i < count; ++i) b.values[i] = 10 + i;
        config::TaskKp k{};
        const Error e = decode_item(b, 3, &k);
        assert_int_equal(static_cast<int>(e), static_cast<int>(count == 3 || count == 6 ? Error::kNone : Error::kBadPayload));
        if (e == Error::kNone) {
            assert_int_equal(k.count, count);
            assert_int_equal(k.v[count - 1], 10 + count - 1);
        }
    }
}

// Values at their documented positions: JOINT_MOVE [profile, duration, q1: N, vmax: N, amax: N, jmax: N],
// CIRCLE [profile, duration, accel, amax, radius, centre: 3, normal: 3], FOURIER_HARMONIC, FRICTION.
void test_documented_offsets(void**) {
    trajectory::JointMove m{};
    m.profile = 3;
    m.duration_ticks = 250;
    for (int j = 0; j < 3; ++j) m.q1[j] = 10 + j, m.limits.vmax[j] = 20 + j, m.limits.amax[j] = 30 + j, m.limits.jmax[j] = 40 + j;
    ParamBlock b{};
    assert_true(encode_item(m, 3, &b));
    const int32_t want[] = {3, 250, 10, 11, 12, 20, 21, 22, 30, 31, 32, 40, 41, 42};
    assert_int_equal(b.count, 14);
    assert_memory_equal(b.values, want, sizeof want);

    trajectory::Circle c{};
    c.profile = 1, c.duration_ticks = 2, c.accel_ticks = 3, c.amax = 4, c.radius = 5;
    for (int i = 0; i < 3; ++i) c.centre[i] = 6 + i, c.normal[i] = 9 + i;
    assert_true(encode_item(c, 7, &b));
    const int32_t want_c[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    assert_int_equal(b.count, 11);
    assert_memory_equal(b.values, want_c, sizeof want_c);

    // FOURIER_HARMONIC [l, a: N, b: N]; FRICTION [on, viscous: N, coulomb: N, offset: N, band: N].
    trajectory::FourierHarmonic h{};
    h.l = 2;
    for (int j = 0; j < 3; ++j) h.a[j] = 10 + j, h.b[j] = 20 + j;
    assert_true(encode_item(h, 3, &b));
    const int32_t want_h[] = {2, 10, 11, 12, 20, 21, 22};
    assert_int_equal(b.count, 7);
    assert_memory_equal(b.values, want_h, sizeof want_h);
    config::Friction f{};
    f.on = 1;
    for (int j = 0; j < 2; ++j) f.viscous[j] = 10 + j, f.coulomb[j] = 20 + j, f.offset[j] = 30 + j, f.band[j] = 40 + j;
    assert_true(encode_item(f, 2, &b));
    const int32_t want_f[] = {1, 10, 11, 20, 21, 30, 31, 40, 41};
    assert_int_equal(b.count, 9);
    assert_memory_equal(b.values, want_f, sizeof want_f);
}

// Dispatch: the handler of the block's kind runs with the decoded item;
// unknown kinds and wrong shapes never reach a handler.
void test_dispatch(void**) {
    int ran = 0;
    const auto handler = [&](const auto& item) {
        ++ran;
        using Item = std::decay_t<decltype(item)>;
        return Item::kKind == config::Telemetry::kKind && reinterpret_cast<const config::Telemetry&>(item).every == 7
                   ? Error::kNone
                   : Error::kBadValue;
    };
    ParamBlock b{};
    b.kind = config::Telemetry::kKind;
    b.count = 1;
    b.values[0] = 7;
    assert_int_equal(static_cast<int>(dispatch_item<config::ConfigureItems>(b, 3, handler)), static_cast<int>(Error::kNone));
    b.count = 2;
    assert_int_equal(static_cast<int>(dispatch_item<config::ConfigureItems>(b, 3, handler)),
                     static_cast<int>(Error::kBadPayload));
    b.kind = 99;
    assert_int_equal(static_cast<int>(dispatch_item<config::ConfigureItems>(b, 3, handler)),
                     static_cast<int>(Error::kUnknownKind));
    b.kind = 0;
    assert_int_equal(static_cast<int>(dispatch_item<trajectory::TrajectoryItems>(b, 3, handler)),
                     static_cast<int>(Error::kUnknownKind));
    assert_int_equal(ran, 1);
}

// A block that would not fit a ParamBlock is refused by the encoder.
void test_encoder_capacity(void**) {
    trajectory::Sinusoid s{};
    ParamBlock b{};
    assert_true(encode_item(s, 7, &b));  // 28 values
    assert_int_equal(b.count, 28);
    config::TaskKp k{};
    k.count = 4;  // neither 3 nor 6
    assert_false(encode_item(k, 3, &b));
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_configure_items_round_trip), cmocka_unit_test(test_trajectory_items_round_trip),
        cmocka_unit_test(test_task_gains_three_or_six),    cmocka_unit_test(test_documented_offsets),
        cmocka_unit_test(test_dispatch),                   cmocka_unit_test(test_encoder_capacity),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
