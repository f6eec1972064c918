#include "pickle_machine.h"

#include <bit>
#include <cstdio>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "ggcnn/model_error.h"

namespace ggcnn::pickle {

const char* kind_name(Value::Kind kind) {
  switch (kind) {
    case Value::Kind::none:
      return "None";
    case Value::Kind::boolean:
      return "bool";
    case Value::Kind::integer:
      return "int";
    case Value::Kind::big_integer:
      return "int (wide)";
    case Value::Kind::floating:
      return "float";
    case Value::Kind::string:
      return "str";
    case Value::Kind::tuple:
      return "tuple";
    case Value::Kind::list:
      return "list";
    case Value::Kind::dict:
      return "dict";
    case Value::Kind::global:
      return "global";
    case Value::Kind::opaque:
      return "object";
  }
  return "?";
}

namespace {

// Opcode values from CPython's Lib/pickle.py (protocols 0-2).
enum Opcode : unsigned char {
  MARK = '(',
  STOP = '.',
  POP = '0',
  POP_MARK = '1',
  DUP = '2',
  BININT = 'J',
  BININT1 = 'K',
  BININT2 = 'M',
  NONE = 'N',
  BINPERSID = 'Q',
  REDUCE = 'R',
  BINSTRING = 'T',
  SHORT_BINSTRING = 'U',
  BINUNICODE = 'X',
  APPEND = 'a',
  BUILD = 'b',
  GLOBAL = 'c',
  DICT = 'd',
  EMPTY_DICT = '}',
  APPENDS = 'e',
  BINGET = 'h',
  LONG_BINGET = 'j',
  LIST = 'l',
  EMPTY_LIST = ']',
  BINPUT = 'q',
  LONG_BINPUT = 'r',
  SETITEM = 's',
  TUPLE = 't',
  EMPTY_TUPLE = ')',
  SETITEMS = 'u',
  BINFLOAT = 'G',
  PROTO = 0x80,
  TUPLE1 = 0x85,
  TUPLE2 = 0x86,
  TUPLE3 = 0x87,
  NEWTRUE = 0x88,
  NEWFALSE = 0x89,
  LONG1 = 0x8a,
  LONG4 = 0x8b,
};

ValuePtr make(Value::Kind kind) {
  auto v = std::make_shared<Value>();
  v->kind = kind;
  return v;
}

class Machine {
 public:
  Machine(std::span<const unsigned char> bytes, std::size_t offset, const Hooks& hooks,
          const std::string& context)
      : bytes_(bytes), pos_(offset), hooks_(hooks), context_(context) {}

  Result run() {
    while (true) {
      op_pos_ = pos_;
      const unsigned char op = read_u8();
      op_ = op;
      if (op == STOP) {
        if (stack_.size() != 1 || !marks_.empty()) fail("STOP with a malformed stack");
        return {stack_.back(), pos_};
      }
      step(op);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    char where[64];
    std::snprintf(where, sizeof where,
                  "pickle opcode 0x%02x at offset %zu: ", static_cast<unsigned>(op_), op_pos_);
    throw ModelError(context_ + ": " + where + what);
  }

  void need(std::size_t n) const {
    if (pos_ > bytes_.size() || bytes_.size() - pos_ < n) {
      fail("truncated (needs " + std::to_string(n) + " more bytes)");
    }
  }
  unsigned char read_u8() {
    if (pos_ >= bytes_.size()) {
      op_pos_ = pos_;
      throw ModelError(context_ + ": truncated pickle (no STOP opcode before offset " +
                       std::to_string(pos_) + ")");
    }
    return bytes_[pos_++];
  }
  std::uint64_t read_le(std::size_t n) {
    need(n);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= std::uint64_t{bytes_[pos_ + i]} << (8 * i);
    pos_ += n;
    return v;
  }
  std::string read_bytes(std::size_t n) {
    need(n);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::string read_line() {
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
    if (pos_ >= bytes_.size()) fail("truncated (unterminated line)");
    std::string s(reinterpret_cast<const char*>(bytes_.data() + start), pos_ - start);
    ++pos_;
    return s;
  }

  void push(ValuePtr v) { stack_.push_back(std::move(v)); }
  ValuePtr pop() {
    const std::size_t floor = marks_.empty() ? 0 : marks_.back();
    if (stack_.size() <= floor) fail("stack underflow");
    ValuePtr v = std::move(stack_.back());
    stack_.pop_back();
    return v;
  }
  ValuePtr& top() {
    const std::size_t floor = marks_.empty() ? 0 : marks_.back();
    if (stack_.size() <= floor) fail("stack underflow");
    return stack_.back();
  }
  // Everything above the innermost mark, which is removed.
  std::vector<ValuePtr> pop_to_mark() {
    if (marks_.empty()) fail("no MARK on the stack");
    const std::size_t mark = marks_.back();
    marks_.pop_back();
    std::vector<ValuePtr> items(stack_.begin() + static_cast<std::ptrdiff_t>(mark), stack_.end());
    stack_.resize(mark);
    return items;
  }
  ValuePtr tuple_of(std::vector<ValuePtr> items) {
    ValuePtr t = make(Value::Kind::tuple);
    t->items = std::move(items);
    return t;
  }
  ValuePtr integer(std::int64_t i) {
    ValuePtr v = make(Value::Kind::integer);
    v->integer = i;
    return v;
  }
  ValuePtr string(std::string s) {
    ValuePtr v = make(Value::Kind::string);
    v->text = std::move(s);
    return v;
  }
  ValuePtr long_value(std::size_t n) {
    const std::string raw = read_bytes(n);
    if (n > 8) {
      ValuePtr v = make(Value::Kind::big_integer);
      v->text = raw;
      return v;
    }
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < n; ++i) {
      u |= std::uint64_t{static_cast<unsigned char>(raw[i])} << (8 * i);
    }
    if (n > 0 && n < 8 && (static_cast<unsigned char>(raw[n - 1]) & 0x80u) != 0) {
      u |= ~std::uint64_t{0} << (8 * n);  // sign-extend
    }
    return integer(static_cast<std::int64_t>(u));
  }
  // Pickle can make a container hold itself (through the memo); a state_dict never
  // does, and shared_ptr values in a cycle would never be freed, so such an insertion is
  // refused. The walk is bounded so that a crafted file cannot make it quadratic.
  void refuse_cycle(const Value& container, const ValuePtr& item) {
    std::vector<const Value*> todo{item.get()};
    std::unordered_set<const Value*> seen;
    while (!todo.empty()) {
      const Value* v = todo.back();
      todo.pop_back();
      if (v == &container) fail("a container that holds itself is not a state_dict");
      if (v->items.empty() && v->entries.empty()) continue;
      if (!seen.insert(v).second) continue;
      if (walk_budget_ < v->items.size() + 2 * v->entries.size())
        fail("object graph too large to be a state_dict");
      walk_budget_ -= v->items.size() + 2 * v->entries.size();
      for (const auto& i : v->items) todo.push_back(i.get());
      for (const auto& [k, x] : v->entries) {
        todo.push_back(k.get());
        todo.push_back(x.get());
      }
    }
  }

  void set_items(Value& dict, const std::vector<ValuePtr>& kv) {
    if (dict.kind != Value::Kind::dict)
      fail(std::string("SETITEM(S) on a ") + kind_name(dict.kind));
    if (kv.size() % 2 != 0) fail("odd number of items for SETITEMS");
    for (const auto& v : kv) refuse_cycle(dict, v);
    for (std::size_t i = 0; i < kv.size(); i += 2) {
      bool replaced = false;
      for (auto& [key, value] : dict.entries) {
        if (key->kind == Value::Kind::string && kv[i]->kind == Value::Kind::string &&
            key->text == kv[i]->text) {
          value = kv[i + 1];
          replaced = true;
        }
      }
      if (!replaced) dict.entries.emplace_back(kv[i], kv[i + 1]);
    }
  }
  void append_items(Value& list, std::vector<ValuePtr> items) {
    if (list.kind != Value::Kind::list) fail(std::string("APPEND(S) on a ") + kind_name(list.kind));
    for (const auto& item : items) refuse_cycle(list, item);
    for (auto& item : items) list.items.push_back(std::move(item));
  }
  ValuePtr memo_get(std::uint64_t key) {
    const auto it = memo_.find(key);
    if (it == memo_.end()) fail("memo key " + std::to_string(key) + " not defined");
    return it->second;
  }

  void step(unsigned char op) {
    switch (op) {
      case PROTO: {
        const unsigned char version = read_u8();
        if (version > 2) fail("pickle protocol " + std::to_string(version) + " is not supported");
        break;
      }
      case MARK:
        marks_.push_back(stack_.size());
        break;
      case POP:
        pop();
        break;
      case POP_MARK:
        pop_to_mark();
        break;
      case DUP:
        push(top());
        break;
      case NONE:
        push(make(Value::Kind::none));
        break;
      case NEWTRUE:
      case NEWFALSE: {
        ValuePtr v = make(Value::Kind::boolean);
        v->boolean = op == NEWTRUE;
        push(v);
        break;
      }
      case BININT1:
        push(integer(static_cast<std::int64_t>(read_le(1))));
        break;
      case BININT2:
        push(integer(static_cast<std::int64_t>(read_le(2))));
        break;
      case BININT:
        push(integer(static_cast<std::int32_t>(static_cast<std::uint32_t>(read_le(4)))));
        break;
      case LONG1:
        push(long_value(static_cast<std::size_t>(read_le(1))));
        break;
      case LONG4:
        push(long_value(static_cast<std::size_t>(read_le(4))));
        break;
      case BINFLOAT: {
        need(8);
        std::uint64_t u = 0;  // big-endian IEEE 754 double
        for (int i = 0; i < 8; ++i) u = (u << 8) | bytes_[pos_++];
        ValuePtr v = make(Value::Kind::floating);
        v->floating = std::bit_cast<double>(u);
        push(v);
        break;
      }
      case BINUNICODE:
      case BINSTRING:
        push(string(read_bytes(static_cast<std::size_t>(read_le(4)))));
        break;
      case SHORT_BINSTRING:
        push(string(read_bytes(static_cast<std::size_t>(read_le(1)))));
        break;
      case EMPTY_TUPLE:
        push(tuple_of({}));
        break;
      case TUPLE:
        push(tuple_of(pop_to_mark()));
        break;
      case TUPLE1:
      case TUPLE2:
      case TUPLE3: {
        const std::size_t n = op - TUPLE1 + 1u;
        std::vector<ValuePtr> items(n);
        for (std::size_t i = n; i-- > 0;) items[i] = pop();
        push(tuple_of(std::move(items)));
        break;
      }
      case EMPTY_LIST:
        push(make(Value::Kind::list));
        break;
      case LIST: {
        ValuePtr l = make(Value::Kind::list);
        l->items = pop_to_mark();
        push(l);
        break;
      }
      case APPEND: {
        ValuePtr item = pop();
        append_items(*top(), {item});
        break;
      }
      case APPENDS: {
        std::vector<ValuePtr> items = pop_to_mark();
        append_items(*top(), std::move(items));
        break;
      }
      case EMPTY_DICT:
        push(make(Value::Kind::dict));
        break;
      case DICT: {
        ValuePtr d = make(Value::Kind::dict);
        set_items(*d, pop_to_mark());
        push(d);
        break;
      }
      case SETITEM: {
        ValuePtr value = pop();
        ValuePtr key = pop();
        set_items(*top(), {key, value});
        break;
      }
      case SETITEMS: {
        std::vector<ValuePtr> kv = pop_to_mark();
        set_items(*top(), kv);
        break;
      }
      case BINPUT:
        memo_[read_le(1)] = top();
        break;
      case LONG_BINPUT:
        memo_[read_le(4)] = top();
        break;
      case BINGET:
        push(memo_get(read_le(1)));
        break;
      case LONG_BINGET:
        push(memo_get(read_le(4)));
        break;
      case GLOBAL: {
        ValuePtr g = make(Value::Kind::global);
        g->module = read_line();
        g->name = read_line();
        push(g);
        break;
      }
      case REDUCE: {
        ValuePtr args = pop();
        ValuePtr callable = pop();
        if (callable->kind != Value::Kind::global) fail("REDUCE on a non-global callable");
        if (args->kind != Value::Kind::tuple) fail("REDUCE arguments are not a tuple");
        if (!hooks_.reduce) fail("REDUCE of " + callable->module + "." + callable->name);
        ValuePtr result = hooks_.reduce(*callable, *args);
        if (!result) fail("REDUCE of " + callable->module + "." + callable->name + " gave nothing");
        push(std::move(result));
        break;
      }
      case BUILD: {
        // Sets an object's state (__setstate__ / __dict__ update). torch.save uses it
        // only to attach `_metadata` to the state_dict OrderedDict; the state carries no
        // weights, so it is dropped for dicts and refused for anything else.
        pop();
        if (top()->kind != Value::Kind::dict) {
          fail(std::string("BUILD on a ") + kind_name(top()->kind) + " is not supported");
        }
        break;
      }
      case BINPERSID: {
        ValuePtr pid = pop();
        if (!hooks_.persistent_load) fail("persistent ids are not supported here");
        ValuePtr result = hooks_.persistent_load(*pid);
        if (!result) fail("persistent id could not be resolved");
        push(std::move(result));
        break;
      }
      default:
        fail("unknown or unsupported opcode");
    }
  }

  std::span<const unsigned char> bytes_;
  std::size_t pos_;
  std::size_t walk_budget_ = 10'000'000;  // container members visited by refuse_cycle
  std::size_t op_pos_ = 0;
  unsigned char op_ = 0;
  const Hooks& hooks_;
  const std::string& context_;
  std::vector<ValuePtr> stack_;
  std::vector<std::size_t> marks_;
  std::unordered_map<std::uint64_t, ValuePtr> memo_;
};

}  // namespace

Result unpickle(std::span<const unsigned char> bytes, std::size_t offset, const Hooks& hooks,
                const std::string& context) {
  return Machine(bytes, offset, hooks, context).run();
}

}  // namespace ggcnn::pickle
