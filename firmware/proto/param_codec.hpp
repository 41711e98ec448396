// The codec of the typed command payloads: every CONFIGURE item and every
// TRAJECTORY kind is a struct (proto/configure_items.hpp,
// proto/trajectory_items.hpp) whose fields(w) lists its values in wire order;
// encode, decode and the protocol documentation all walk that one list, so a
// layout is written once. The payload is a ParamBlock (kind byte, count,
// int32 values): real quantities raw Q16.16 in SI units, ticks, counts and
// enumerations plain int32.
//
// An item struct:
//   struct Kp {
//       static constexpr uint8_t kKind = 1;          // the kind byte (wire format: never renumber)
//       static constexpr const char* kName = "kp";   // host messages and docs
//       static constexpr const char* kDoc = "...";   // the docs' one line: meaning, range, default
//       int32_t v[kMaxJoints];
//       template <class W> constexpr void fields(W& w) { w.joints({"kp", Rep::kQ16, "N·m/rad"}, v); }
//   };
// and one entry in its table (ConfigureItems / TrajectoryItems). Decoding
// checks only the shape (the count the fields imply for n joints: else
// kBadPayload); what the values mean and their ranges the application checks.
//
// Decoding is table-driven: fields(w) is constexpr, so a walk at compile time
// gives each item its Shape (the fields' widths in wire order), and one
// out-of-line decoder copies any block into any item by its shape (one
// inlined decoder per item was ~3 KB of the image). For that an item's
// members are its fields in wire order (a base's first); the round-trip test
// (tests/unit/test_proto_codec.cpp) checks every item's layout.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "proto/error.hpp"
#include "proto/messages.hpp"

namespace tauq::proto {

// How a value is carried.
enum class Rep : uint8_t {
    kQ16,  // raw Q16.16 of an SI value (value · 65536)
    kQ20,  // raw Q11.20 of an SI value (value · 2^20): the Cartesian paths' geometry, to 0.95 µm
    kInt,  // plain int32: ticks, counts, an enumeration or a flag
};

struct FieldSpec {
    const char* name;
    Rep rep;
    const char* unit;  // SI unit, or the enumeration's values
};

// How wide a field is: on the wire (values) and in the item (int32 slots).
enum class Width : uint8_t {
    kOne,         // 1 value, 1 slot
    kThree,       // 3 values, 3 slots
    kJoints,      // n values (the robot's joints), kMaxJoints slots
    kThreeOrSix,  // 3 or 6 values (as many as the block has left), 6 slots, then the count (a uint8_t slot)
};

// The int32 slots a field takes in its item.
constexpr std::size_t kSlotBytes = sizeof(int32_t);
constexpr unsigned slot_count(Width w) {
    return w == Width::kOne ? 1u : w == Width::kThree ? 3u : w == Width::kJoints ? kMaxJoints : 7u;
}

// An item's fields, in wire order.
struct Shape {
    static constexpr unsigned kMaxFields = 8;
    uint8_t fields = 0;
    Width width[kMaxFields] = {};
};

// The walkers an item's fields(w) is called with.
// Packs an item's values into a block.
class ParamWriter {
public:
    ParamWriter(ParamBlock* out, unsigned n) : out_(out), n_(n) { out_->count = 0; }
    bool ok() const { return ok_; }
    void one(const FieldSpec&, const int32_t& v) { put(&v, 1); }
    void three(const FieldSpec&, const int32_t (&v)[3]) { put(v, 3); }
    void joints(const FieldSpec&, const int32_t (&v)[kMaxJoints]) { put(v, n_); }
    // 3 (position) or 6 (position, orientation) values, as *count says.
    void three_or_six(const FieldSpec&, const int32_t (&v)[6], const uint8_t& count) {
        if (count != 3 && count != 6) ok_ = false;
        put(v, count == 6 ? 6 : 3);
    }

private:
    void put(const int32_t* v, unsigned k) {
        if (!ok_ || out_->count + k > kMaxParams) {
            ok_ = false;
            return;
        }
        for (unsigned i = 0; i < k; ++i) out_->values[out_->count + i] = v[i];
        out_->count = static_cast<uint8_t>(out_->count + k);
    }
    ParamBlock* out_;
    unsigned n_;
    bool ok_ = true;
};

// The walker that records an item's shape (at compile time).
class ShapeWalker {
public:
    constexpr void one(const FieldSpec&, const int32_t&) { add(Width::kOne); }
    constexpr void three(const FieldSpec&, const int32_t (&)[3]) { add(Width::kThree); }
    constexpr void joints(const FieldSpec&, const int32_t (&)[kMaxJoints]) { add(Width::kJoints); }
    constexpr void three_or_six(const FieldSpec&, const int32_t (&)[6], const uint8_t&) { add(Width::kThreeOrSix); }
    Shape shape;

private:
    constexpr void add(Width w) {
        if (shape.fields < Shape::kMaxFields) shape.width[shape.fields] = w;
        ++shape.fields;  // one too many fails shape_of's check
    }
};

// Item's shape, and the bytes its fields take in the item.
template <class Item>
constexpr Shape shape_of() {
    Item item{};
    ShapeWalker w;
    item.fields(w);
    return w.shape;
}
constexpr std::size_t slot_bytes(const Shape& s) {
    std::size_t bytes = 0;
    for (unsigned i = 0; i < s.fields && i < Shape::kMaxFields; ++i) bytes += kSlotBytes * slot_count(s.width[i]);
    return bytes;
}
template <class Item>
struct ItemShape {
    static constexpr Shape kShape = shape_of<Item>();
    static_assert(kShape.fields <= Shape::kMaxFields, "an item of more fields than Shape::kMaxFields");
    // The decoder writes the fields one after another: the item is nothing else.
    static_assert(std::is_trivially_copyable_v<Item>, "an item is plain int32 fields");
    static_assert(slot_bytes(kShape) == sizeof(Item) || (kShape.fields == 0 && std::is_empty_v<Item>),
                  "an item's members are its fields, in wire order");
};

// The one decoder: block b into the fields at `item` (shape s) for n joints;
// kBadPayload unless b has exactly the values s implies.
[[gnu::noinline]] inline Error decode_shape(const ParamBlock& b, unsigned n, const Shape& s, unsigned char* item) {
    if (n > kMaxJoints) {
        for (unsigned i = 0; i < s.fields; ++i)
            if (s.width[i] == Width::kJoints) return Error::kBadPayload;
    }
    unsigned at = 0;
    for (unsigned i = 0; i < s.fields; ++i) {
        const Width w = s.width[i];
        const unsigned k = w == Width::kOne      ? 1u
                           : w == Width::kThree  ? 3u
                           : w == Width::kJoints ? n
                                                 : (b.count - at == 6u ? 6u : 3u);
        if (at + k > b.count) return Error::kBadPayload;
        std::memcpy(item, &b.values[at], kSlotBytes * k);
        at += k;
        if (w == Width::kThreeOrSix) item[kSlotBytes * 6] = static_cast<unsigned char>(k);  // the count after the 6 slots
        item += kSlotBytes * slot_count(w);
    }
    return at == b.count ? Error::kNone : Error::kBadPayload;
}

// The block of `item` for an n-joint robot; false if it does not fit.
template <class Item>
bool encode_item(Item item, unsigned n, ParamBlock* out) {
    out->kind = Item::kKind;
    ParamWriter w(out, n);
    item.fields(w);
    return w.ok();
}

// *out from block b (whose kind is Item's); kBadPayload if the count is not
// the one Item's fields imply for n joints.
template <class Item>
Error decode_item(const ParamBlock& b, unsigned n, Item* out) {
    return decode_shape(b, n, ItemShape<Item>::kShape, reinterpret_cast<unsigned char*>(out));
}

// A table of item structs (no two with one kind byte).
template <class... Items>
struct ItemList {};

namespace detail {
// The kind bytes and shapes of a table, in table order (rodata).
template <class List>
struct Table;
template <class... Items>
struct Table<ItemList<Items...>> {
    static constexpr unsigned kCount = sizeof...(Items);
    static constexpr uint8_t kKinds[kCount] = {Items::kKind...};
    static constexpr Shape kShapes[kCount] = {ItemShape<Items>::kShape...};
    static constexpr unsigned kMaxBytes = [] {
        unsigned m = 1;
        for (unsigned bytes : {static_cast<unsigned>(sizeof(Items))...}) m = bytes > m ? bytes : m;
        return m;
    }();
};

// The index of `kind` in kinds[0..count), count if absent.
[[gnu::noinline]] inline unsigned find_kind(const uint8_t* kinds, unsigned count, uint8_t kind) {
    unsigned i = 0;
    while (i < count && kinds[i] != kind) ++i;
    return i;
}

// f(the item of kind `kind` that decode_shape wrote into `fields`). An item
// is an implicit-lifetime type (trivially copyable, an aggregate), so
// decode_shape's memcpy into the byte buffer created it there (P0593, a
// defect report for C++17 too): no copy per item.
template <class F>
Error call_item(uint8_t, const unsigned char*, F&&, ItemList<>) {
    return Error::kUnknownKind;
}
template <class F, class Item, class... Rest>
Error call_item(uint8_t kind, const unsigned char* fields, F&& f, ItemList<Item, Rest...>) {
    if (kind != Item::kKind) return call_item(kind, fields, f, ItemList<Rest...>{});
    static_assert(alignof(Item) <= 4, "the buffer is aligned to 4");
    return f(*std::launder(reinterpret_cast<const Item*>(fields)));
}

template <class F>
void each_item(F&&, ItemList<>) {}
template <class F, class Item, class... Rest>
void each_item(F&& f, ItemList<Item, Rest...>) {
    f(Item{});
    each_item(f, ItemList<Rest...>{});
}
}  // namespace detail

// Decodes block b as the item of List with its kind and returns f(item), an
// Error; kUnknownKind if List has no such kind, kBadPayload if the count is
// wrong. One lookup and one decoder for every item; per item only the call of f.
template <class List, class F>
Error dispatch_item(const ParamBlock& b, unsigned n, F&& f) {
    using T = detail::Table<List>;
    const unsigned i = detail::find_kind(T::kKinds, T::kCount, b.kind);
    if (i == T::kCount) return Error::kUnknownKind;
    alignas(4) unsigned char fields[T::kMaxBytes] = {};
    const Error e = decode_shape(b, n, T::kShapes[i], fields);
    return e != Error::kNone ? e : detail::call_item(b.kind, fields, f, List{});
}

// f(Item{}) for every item of List, in table order (the docs, the tests).
template <class List, class F>
void for_each_item(F&& f) {
    detail::each_item(f, List{});
}

}  // namespace tauq::proto
