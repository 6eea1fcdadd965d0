// A single node instance run outside any plan, with storage for its ports, for
// unit tests of node kernels. Unconnected Scalar inputs take their same-named
// parameter, as the compiler does.
#pragma once

#include "graph/node_registry.h"

#include <memory>
#include <vector>

namespace kg::test {

// One node instance with storage for its ports (any value types).
class Harness {
public:
    Harness(const NodeRegistry& r, const QString& type, const QVariantMap& params = {})
    {
        info_ = r.find(type);
        QVariantMap values;
        for (const ParamSpec& p : info_->params)
            values[p.name] = checkParamValue(p, params.value(p.name, p.defaultValue), nullptr).value_or(QVariant());
        node_ = info_->create();
        ok_ = node_->configure(ParamValues(values), &error_);
        node_->prepare({60.0});
        node_->reset();
        for (const auto* ports : {&info_->inputs, &info_->outputs})
            for (const PortSpec& p : *ports) {
                const TypeInfo* t = TypeTable::instance().find(p.type);
                auto* mem = static_cast<std::byte*>(::operator new(t->size, std::align_val_t(64)));
                t->construct(mem);
                storage_.push_back({mem, t});
            }
        const std::size_t nIn = info_->inputs.size();
        for (std::size_t i = 0; i < storage_.size(); ++i)
            (i < nIn ? in_ : out_).push_back(storage_[i].first);
        // Unconnected inputs take the same-named parameter, as the compiler does.
        for (std::size_t i = 0; i < nIn; ++i)
            if (info_->inputs[i].type == typeId<Scalar>() && values.contains(info_->inputs[i].name))
                in<Scalar>(int(i)) = values[info_->inputs[i].name].toDouble();
    }
    ~Harness()
    {
        for (auto& [mem, t] : storage_) {
            t->destroy(mem);
            ::operator delete(mem, std::align_val_t(64));
        }
    }
    template <typename T>
    T& in(int i) { return *static_cast<T*>(in_[size_t(i)]); }
    template <typename T>
    const T& out(int i) { return *static_cast<const T*>(out_[size_t(i)]); }
    void run(std::int64_t frame = 0, double rate = 60.0)
    {
        FrameContext f{frame, double(frame) / rate, 1.0 / rate, rate};
        PortIO io;
        inConst_.assign(in_.begin(), in_.end());
        io.in = inConst_.data();
        io.out = out_.data();
        node_->process(f, io);
    }
    Node& node() { return *node_; }
    const NodeTypeInfo& info() const { return *info_; }
    bool configured() const { return ok_; }
    const QString& error() const { return error_; }

private:
    const NodeTypeInfo* info_ = nullptr;
    std::unique_ptr<Node> node_;
    std::vector<std::pair<std::byte*, const TypeInfo*>> storage_;
    std::vector<void*> in_, out_;
    std::vector<const void*> inConst_;
    bool ok_ = false;
    QString error_;
};

} // namespace kg::test
