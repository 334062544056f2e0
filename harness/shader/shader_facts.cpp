#include "shader/shader_facts.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include "shader/glsl_tokens.hpp"

namespace glint {

bool ShaderFacts::output_depends_on(const std::string& uniform) const {
    return std::find(output_uniforms.begin(), output_uniforms.end(), uniform) != output_uniforms.end();
}

namespace {

using namespace glslang;  // the tree's node and operator names
using Names = std::set<std::string>;

// A walk of one stage's tree (glslang is built without RTTI: getAsXxx()
// casts only). Flow-insensitive and name-based: a variable's sources are the
// union over every write to it anywhere, and same-named locals of different
// functions share one entry. Both only add dependences, so "X does not reach
// the output" stays certain. Pseudo-names, which no GLSL identifier can spell:
// "ret:F" (F's return value), "ctx:F" (what decides whether and how often F's
// statements run: its callers' conditions and arguments, its own conditional
// jumps), "kill" (conditions of a discard).
class StageWalk {
public:
    // Beyond these a hostile tree gets no facts rather than the stack or minutes.
    static constexpr int kMaxDepth = 400;
    static constexpr size_t kMaxNodes = 200000;

    bool uncertain = false;
    std::map<std::string, Names> sources;           // written name -> what it was computed from
    std::map<std::string, Names> calls;             // function -> functions it calls
    std::map<std::string, Names> referenced;        // function -> every symbol it names
    std::map<std::string, std::vector<std::string>> parameters;  // function -> parameter names
    Names uniforms, outputs, inputs;                 // declared (user, non-built-in) globals

    void walk_tree(TIntermNode* root, EShLanguage stage) {
        stage_ = stage;
        TIntermAggregate* top = root ? root->getAsAggregate() : nullptr;
        if (!top) {
            uncertain = true;
            return;
        }
        // Parameters first: a call may come before its definition (a prototype).
        for (TIntermNode* n : top->getSequence()) {
            TIntermAggregate* f = n ? n->getAsAggregate() : nullptr;
            if (!f || f->getOp() != EOpFunction) continue;
            std::vector<std::string>& names = parameters[name_of(f->getName())];
            if (f->getSequence().empty()) continue;
            if (TIntermAggregate* params = f->getSequence()[0]->getAsAggregate())
                for (TIntermNode* p : params->getSequence())
                    if (TIntermSymbol* s = p ? p->getAsSymbolNode() : nullptr) names.push_back(key_of(s));
        }
        for (TIntermNode* n : top->getSequence()) {
            if (!n) continue;
            TIntermAggregate* a = n->getAsAggregate();
            if (a && a->getOp() == EOpLinkerObjects) {
                declare(a);
            } else if (a && a->getOp() == EOpFunction) {
                function_ = name_of(a->getName());
                referenced[function_];
                for (size_t i = 1; i < a->getSequence().size(); ++i) expr(a->getSequence()[i]);
            } else {
                function_ = "global";  // a global's initialiser
                expr(n);
            }
            if (uncertain) return;
        }
    }

    // Every name reachable from `from` through `sources`.
    Names closure(const Names& from) const {
        Names seen = from;
        std::vector<std::string> work(from.begin(), from.end());
        while (!work.empty()) {
            const std::string n = work.back();
            work.pop_back();
            const auto it = sources.find(n);
            if (it == sources.end()) continue;
            for (const std::string& s : it->second)
                if (seen.insert(s).second) work.push_back(s);
        }
        return seen;
    }

    // Functions reachable from main(), and the symbols they name.
    Names read_from_main() const {
        Names seen{"main("}, names;
        std::vector<std::string> work{"main("};
        while (!work.empty()) {
            const std::string f = work.back();
            work.pop_back();
            if (const auto r = referenced.find(f); r != referenced.end()) names.insert(r->second.begin(), r->second.end());
            if (const auto c = calls.find(f); c != calls.end())
                for (const std::string& g : c->second)
                    if (seen.insert(g).second) work.push_back(g);
        }
        return names;
    }

private:
    EShLanguage stage_ = EShLangVertex;
    std::string function_;
    std::vector<Names> conditions_;  // the enclosing conditions' sources, innermost last
    int depth_ = 0;
    size_t nodes_ = 0;

    static std::string name_of(const glslang::TString& s) { return std::string(s.c_str(), s.size()); }

    // A local or a parameter is its own variable, apart from a global of the
    // same name it shadows (`vec3 vNormal = ...;` in main() writes no varying).
    // Same-named locals of different functions still share one key: that
    // only adds dependences.
    static std::string key_of(const TIntermSymbol* s) {
        switch (s->getQualifier().storage) {
            case EvqTemporary: case EvqIn: case EvqOut: case EvqInOut: case EvqConstReadOnly:
                return "local:" + name_of(s->getName());
            default: return name_of(s->getName());
        }
    }

    void declare(TIntermAggregate* linker_objects) {
        for (TIntermNode* n : linker_objects->getSequence()) {
            TIntermSymbol* s = n ? n->getAsSymbolNode() : nullptr;
            if (!s) continue;
            const glslang::TType& type = s->getType();
            const std::string name = name_of(s->getName());
            const glslang::TStorageQualifier storage = type.getQualifier().storage;
            const bool user = type.getQualifier().builtIn == glslang::EbvNone && name.rfind("gl_", 0) != 0;
            // An interface block's members are not symbols: follow none of it.
            if (type.getBasicType() == glslang::EbtBlock) {
                if (storage != glslang::EvqBuffer) uncertain = true;
                continue;
            }
            if (!user) continue;
            if (storage == glslang::EvqUniform) uniforms.insert(name);
            if (storage == glslang::EvqVaryingOut) outputs.insert(name);
            if (storage == glslang::EvqVaryingIn) inputs.insert(name);
        }
    }

    Names context() const {
        Names c{"ctx:" + function_};
        for (const Names& n : conditions_) c.insert(n.begin(), n.end());
        return c;
    }

    void add_sources(const std::string& target, const Names& from) {
        Names& s = sources[target];
        s.insert(from.begin(), from.end());
    }

    void written(const std::string& root, const Names& from) {
        Names all = from;
        const Names c = context();
        all.insert(c.begin(), c.end());
        add_sources(root, all);
    }

    // The variable an l-value ends in, and what its indices read. "" when the
    // l-value is not a chain of indexing, swizzles and member selections.
    std::string lvalue(TIntermNode* n, Names& indices) {
        if (TIntermSymbol* s = n->getAsSymbolNode()) {
            referenced[function_].insert(key_of(s));
            return key_of(s);
        }
        if (TIntermBinary* b = n->getAsBinaryNode()) {
            switch (b->getOp()) {
                case EOpIndexDirect: case EOpIndexIndirect: case EOpIndexDirectStruct:
                case EOpVectorSwizzle: case EOpMatrixSwizzle: {
                    const std::string root = lvalue(b->getLeft(), indices);
                    const Names i = expr(b->getRight());
                    indices.insert(i.begin(), i.end());
                    return root;
                }
                default: break;
            }
        }
        return "";
    }

    // Anything that may be written through an argument: its root variable.
    void argument_written(TIntermNode* arg, const Names& from) {
        Names indices;
        const std::string root = lvalue(arg, indices);
        if (root.empty()) return;  // an rvalue argument: nothing is written through it
        indices.insert(from.begin(), from.end());
        written(root, indices);
    }

    Names union_of(const TIntermSequence& seq) {
        Names out;
        for (TIntermNode* c : seq) {
            const Names n = expr(c);
            out.insert(n.begin(), n.end());
        }
        return out;
    }

    // What the value of `n` depends on, recording every write inside it.
    Names expr(TIntermNode* n) {
        if (!n || uncertain) return {};
        if (++nodes_ > kMaxNodes || depth_ >= kMaxDepth) {
            uncertain = true;
            return {};
        }
        ++depth_;
        Names out = visit(n);
        --depth_;
        return out;
    }

    Names visit(TIntermNode* n) {
        if (TIntermSymbol* s = n->getAsSymbolNode()) {
            if (s->getType().getBasicType() == glslang::EbtBlock && s->getType().getQualifier().storage != glslang::EvqBuffer)
                uncertain = true;
            const std::string name = key_of(s);
            referenced[function_].insert(name);
            return {name};
        }
        if (n->getAsConstantUnion()) return {};
        if (TIntermBinary* b = n->getAsBinaryNode()) {
            if (b->getOp() >= EOpAssign && b->getOp() <= EOpRightShiftAssign) {
                Names from = expr(b->getRight());
                Names indices;
                const std::string root = lvalue(b->getLeft(), indices);
                if (root.empty()) {
                    uncertain = true;
                    return {};
                }
                from.insert(indices.begin(), indices.end());
                written(root, from);
                from.insert(root);
                return from;
            }
            Names l = expr(b->getLeft());
            const Names r = expr(b->getRight());
            l.insert(r.begin(), r.end());
            return l;
        }
        if (TIntermUnary* u = n->getAsUnaryNode()) {
            switch (u->getOp()) {
                case EOpPostIncrement: case EOpPostDecrement: case EOpPreIncrement: case EOpPreDecrement: {
                    Names indices;
                    const std::string root = lvalue(u->getOperand(), indices);
                    if (root.empty()) {
                        uncertain = true;
                        return {};
                    }
                    written(root, indices);
                    indices.insert(root);
                    return indices;
                }
                default: return expr(u->getOperand());
            }
        }
        if (TIntermAggregate* a = n->getAsAggregate()) return aggregate(a);
        if (TIntermSelection* s = n->getAsSelectionNode()) {
            Names c = expr(s->getCondition());
            conditions_.push_back(c);
            const Names t = expr(s->getTrueBlock());
            const Names f = expr(s->getFalseBlock());
            conditions_.pop_back();
            c.insert(t.begin(), t.end());
            c.insert(f.begin(), f.end());
            return c;
        }
        if (TIntermLoop* l = n->getAsLoopNode()) {
            Names c = expr(l->getTest());
            const Names t = expr(l->getTerminal());
            c.insert(t.begin(), t.end());
            conditions_.push_back(c);
            expr(l->getBody());
            // The terminal runs under the test, and the test again after it.
            expr(l->getTerminal());
            expr(l->getTest());
            conditions_.pop_back();
            return {};
        }
        if (TIntermSwitch* s = n->getAsSwitchNode()) {
            conditions_.push_back(expr(s->getCondition()));
            expr(s->getBody());
            conditions_.pop_back();
            return {};
        }
        if (TIntermBranch* b = n->getAsBranchNode()) {
            const Names e = expr(b->getExpression());
            const Names c = context();
            switch (b->getFlowOp()) {
                case EOpReturn: {
                    Names all = e;
                    all.insert(c.begin(), c.end());
                    add_sources("ret:" + function_, all);
                    break;
                }
                case EOpKill: case EOpTerminateInvocation: case EOpDemote: add_sources("kill", c); break;
                default: break;
            }
            // A jump under a condition decides what runs after it, in this function.
            if (!conditions_.empty() && b->getFlowOp() != EOpCase && b->getFlowOp() != EOpDefault)
                add_sources("ctx:" + function_, c);
            return e;
        }
        // A node kind glint does not know: no facts from this tree.
        uncertain = true;
        return {};
    }

    Names aggregate(TIntermAggregate* a) {
        const TIntermSequence& seq = a->getSequence();
        switch (a->getOp()) {
            case EOpFunctionCall: {
                const std::string callee = name_of(a->getName());
                calls[function_].insert(callee);
                Names args = union_of(seq);
                const Names c = context();
                Names into_callee = args;
                into_callee.insert(c.begin(), c.end());
                add_sources("ctx:" + callee, into_callee);
                // Parameters carry the arguments; out and inout ones carry back
                // whatever the callee computed (every argument, to be safe).
                Names back{"ret:" + callee, "ctx:" + callee};
                for (const std::string& p : parameters[callee]) {
                    add_sources(p, {"ctx:" + callee});
                    back.insert(p);
                }
                for (TIntermNode* arg : seq) argument_written(arg, back);
                args.insert("ret:" + callee);
                return args;
            }
            case EOpModf: case EOpFrexp: case EOpAddCarry: case EOpSubBorrow: case EOpUMulExtended:
            case EOpIMulExtended: {
                // Built-ins with out parameters.
                const Names args = union_of(seq);
                for (TIntermNode* arg : seq) argument_written(arg, args);
                return args;
            }
            case EOpLinkerObjects: declare(a); return {};
            case EOpFunction: uncertain = true; return {};  // a nested definition: not GLSL
            default: return union_of(seq);
        }
    }
};

// The vertex shader's `out`/`varying` declaration of `name`: its student line.
int declaration_line(const TokenizedSource& src, const std::string& name, int prelude_lines) {
    for (size_t i = 0; i < src.tokens.size(); ++i) {
        const Token& t = src.tokens[i];
        if (t.directive >= 0 || t.kind != TokenKind::identifier || t.spelling != name) continue;
        for (size_t j = i; j-- > 0;) {
            const Token& q = src.tokens[j];
            if (q.directive >= 0 || q.is(";") || q.is("{") || q.is("}") || q.is("(")) break;
            if (q.is("out") || q.is("varying")) return t.line > prelude_lines ? t.line - prelude_lines : 0;
        }
    }
    return 0;
}

}  // namespace

ShaderFacts analyse_shader_facts(const glslang::TIntermediate& vertex, const glslang::TIntermediate& fragment,
                                 const ShaderFile& vertex_file) {
    ShaderFacts facts;
    StageWalk v, f;
    v.walk_tree(vertex.getTreeRoot(), EShLangVertex);
    f.walk_tree(fragment.getTreeRoot(), EShLangFragment);
    if (v.uncertain || f.uncertain) return facts;

    // The fragment output, back through the fragment stage, its inputs, and
    // the vertex stage's writes of them.
    Names outputs = f.outputs;
    outputs.insert("gl_FragColor");
    outputs.insert("gl_FragData");
    Names written;
    for (const std::string& o : outputs)
        if (f.sources.count(o)) written.insert(o);
    facts.output_written = !written.empty();
    written.insert("kill");
    const Names fragment_side = f.closure(written);
    Names varyings;
    for (const std::string& n : fragment_side)
        if (f.inputs.count(n) && v.outputs.count(n)) varyings.insert(n);
    const Names vertex_side = v.closure(varyings);

    // Varyings: declared out in the vertex stage, read by the fragment stage's
    // reachable code on the way to its output, and never the root of any
    // l-value in the vertex stage.
    const Names fragment_reads = f.read_from_main();
    const TokenizedSource vertex_tokens = tokenize_glsl(vertex_file.text);
    for (const std::string& out : varyings) {
        if (!fragment_reads.count(out) || v.sources.count(out)) continue;
        facts.unwritten_varyings.push_back({out, declaration_line(vertex_tokens, out, vertex_file.prelude_lines)});
    }
    Names uniforms;
    for (const std::string& n : fragment_side)
        if (f.uniforms.count(n)) uniforms.insert(n);
    for (const std::string& n : vertex_side)
        if (v.uniforms.count(n)) uniforms.insert(n);
    facts.output_uniforms.assign(uniforms.begin(), uniforms.end());
    Names declared = v.uniforms;
    declared.insert(f.uniforms.begin(), f.uniforms.end());
    facts.declared_uniforms.assign(declared.begin(), declared.end());
    facts.analysed = true;
    return facts;
}

}  // namespace glint
