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
//       template <class W> void fields(W& w) { w.joints({"kp", Rep::kQ16, "N·m/rad"}, v); }
//   };
// and one entry in its table (ConfigureItems / TrajectoryItems). Decoding
// checks only the shape (the count the fields imply for n joints: else
// kBadPayload); what the values mean and their ranges the application checks.
#pragma once

#include <cstdint>

#include "proto/error.hpp"
#include "proto/messages.hpp"

namespace tauq::proto {

// How a value is carried.
enum class Rep : uint8_t {
    kQ16,  // raw Q16.16 of an SI value (value · 65536)
    kInt,  // plain int32: ticks, counts, an enumeration or a flag
};

struct FieldSpec {
    const char* name;
    Rep rep;
    const char* unit;  // SI unit, or the enumeration's values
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

// Unpacks a block into an item; ok() only if the count is exactly the fields'.
class ParamReader {
public:
    ParamReader(const ParamBlock& in, unsigned n) : in_(in), n_(n) {}
    bool ok() const { return ok_ && at_ == in_.count; }
    void one(const FieldSpec&, int32_t& v) { get(&v, 1); }
    void three(const FieldSpec&, int32_t (&v)[3]) { get(v, 3); }
    void joints(const FieldSpec&, int32_t (&v)[kMaxJoints]) {
        if (n_ > kMaxJoints) ok_ = false;
        get(v, n_);
    }
    void three_or_six(const FieldSpec&, int32_t (&v)[6], uint8_t& count) {
        count = in_.count - at_ == 6u ? 6 : 3;
        get(v, count);
    }

private:
    void get(int32_t* v, unsigned k) {
        if (!ok_ || at_ + k > in_.count) {
            ok_ = false;
            return;
        }
        for (unsigned i = 0; i < k; ++i) v[i] = in_.values[at_ + i];
        at_ += k;
    }
    const ParamBlock& in_;
    unsigned n_;
    unsigned at_ = 0;
    bool ok_ = true;
};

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
    ParamReader r(b, n);
    out->fields(r);
    return r.ok() ? Error::kNone : Error::kBadPayload;
}

// A table of item structs (no two with one kind byte).
template <class... Items>
struct ItemList {};

namespace detail {
template <class F>
Error dispatch_item(const ParamBlock&, unsigned, F&&, ItemList<>) {
    return Error::kUnknownKind;
}
template <class F, class Item, class... Rest>
Error dispatch_item(const ParamBlock& b, unsigned n, F&& f, ItemList<Item, Rest...>) {
    if (b.kind != Item::kKind) return dispatch_item(b, n, f, ItemList<Rest...>{});
    Item item{};
    const Error e = decode_item(b, n, &item);
    return e != Error::kNone ? e : f(static_cast<const Item&>(item));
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
// Error; kUnknownKind if List has no such kind, kBadPayload if the count is wrong.
template <class List, class F>
Error dispatch_item(const ParamBlock& b, unsigned n, F&& f) {
    return detail::dispatch_item(b, n, f, List{});
}

// f(Item{}) for every item of List, in table order (the docs, the tests).
template <class List, class F>
void for_each_item(F&& f) {
    detail::each_item(f, List{});
}

}  // namespace tauq::proto
