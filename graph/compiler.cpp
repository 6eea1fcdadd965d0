#include "compiler.h"


namespace kg {

QString CompileResult::errorText() const
{
    QStringList lines;
    for (const CompileError& e : errors)
        lines << e.message;
    return lines.join('\n');
}

CompileResult Compiler::compile(const GraphSnapshot& s)
{
    CompileResult result;
    compile::resolveTypes(s, result.errors);
    const compile::LinkTable links = compile::checkLinks(s, result.errors);
    const std::vector<int> order = compile::orderNodes(s, links, result.errors);
    if (!result.ok())
        return result;

    std::vector<compile::Instance> instances =
        compile::configureNodes(s, order, PrepareContext{s.rate}, instances_, result.errors);
    if (!result.ok())
        return result;
    compile::checkUsedOutputs(s, links, order, instances, result.errors);
    if (!result.ok())
        return result;
    compile::checkGraphContext(s, links, order, instances);
    for (const compile::Instance& i : instances)
        if (!i.bypassed)
            ++(i.reused ? result.reused : result.configured);
    compile::InstanceCache cache = compile::recordInstances(s, order, instances);

    compile::PlanBuilder builder(s, links, order, std::move(instances));
    builder.allocateSlots();
    builder.bindPorts();
    builder.attachTaps();
    result.plan = builder.take();
    instances_ = std::move(cache);
    last_ = s;
    return result;
}

CompileResult Compiler::compileIfChanged(const GraphSnapshot& s)
{
    if (last_ && last_->samePlanAs(s)) {
        CompileResult r;
        r.unchanged = true;
        return r;
    }
    return compile(s);
}

void Compiler::invalidate()
{
    last_.reset();
    instances_.clear();
}

} // namespace kg
