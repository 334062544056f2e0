#include "check/check_args.hpp"

#include <CLI/CLI.hpp>

#include "check/batch_entries.hpp"

namespace glint {

void add_limit_options(CLI::App* app, double& timeout_s, double& memory_limit_mib, const std::string& what) {
    app->add_option("--timeout", timeout_s,
                    "CPU-time limit in seconds for " + what +
                        ", all its threads together (default 10): load on the machine does not stretch it, and a "
                        "pair that runs out of it gets TIMEOUT on every case; the child is also killed after 2 x "
                        "this + 30 s of wall time. The browser cross-check gets 60 s plus this, in wall time, per case")
        ->check(CLI::PositiveNumber);
    app->add_option("--memory-limit", memory_limit_mib,
                    "address-space limit in MiB for " + what + " (default 8192; 0 = none)")
        ->check(CLI::NonNegativeNumber);
}

void add_common_options(CLI::App* app, CommonOptions& o, bool outputs) {
    app->add_option("--root", o.root, "glint data root holding cases/, shaders/, references/ (default: $GLINT_ROOT, else the installed share/glint beside bin/glint, else the source tree)");
    app->add_option("--meshes", o.meshes, "directory of OBJ meshes that cases name (default: $GLINT_MESHES); OBJ cases are n/a without it");
    if (!outputs) return;
    app->add_option("--json", o.json, "write the full report as JSON to FILE");
    app->add_option("--report", o.report, "write per-case result/reference/error PNGs, report.json, summary.txt and index.html (a page of it all) to DIR");
    app->add_option("--junit", o.junit, "write a JUnit XML report (one testcase per case) to FILE");
    app->add_option("--gradescope", o.gradescope,
                    "write Gradescope's results.json (Markdown feedback; one point per applicable case, or as --config "
                    "says) to FILE");
    app->add_option("--config", o.config,
                    "a course file (TOML) for --gradescope: the task's total points, weights and visibility per case "
                    "(glob patterns on case names), which cases count, how n/a cases score; the total is then the "
                    "same for every submission (docs/grading-at-scale.md)");
    add_limit_options(app, o.timeout_s, o.memory_limit_mib, "each shader pair's child process");
    app->add_flag("--verbose", o.verbose,
                  "print every figure per case (metrics, stability, fits, failing pixels, timings, the accounting "
                  "table, the mistakes that explain each case); by default the text says what was checked, the "
                  "verdict, the diagnosis and a line per case (--json and --report always hold everything)");
    app->add_flag("--no-isolation", o.no_isolation, "run the GL work in this process (no time or memory limit; for debugging)");
    app->add_option("--images", o.images,
                    "which cases get result/reference/error PNGs in --report: all (default) or failing (the ones a "
                    "person will look at; much less to write for a class)")
        ->check(CLI::IsMember({"all", "failing"}));
    app->add_option("--repeat", o.repeat, "render each case N times and report the median GL time (default 1); N > 1 also judges the cases one at a time, so that no render is timed beside a judging thread")
        ->check(CLI::Range(1, 1000));
}

void add_check_options(CLI::App* cmd, CheckArgs& args) {
    cmd->add_option("--task", args.task, "lambert | gouraud | phong | blinn-phong | flat")->required();
    cmd->add_option("VERT", args.vert, "vertex shader file (or give --project)");
    cmd->add_option("FRAG", args.frag, "fragment shader file (or give --project)");
    cmd->add_option("--project", args.project,
                    "a ShaderLabWeb project (shaderlab.json, or shaderlab.zip holding state.json; current or legacy "
                    "format): its Model pass's shaders and uniforms (attachments bind, plain values are constants "
                    "unless the contract names the uniform), and its own scene as one more case, project/<name>");
    cmd->add_option("--assets", args.assets,
                    "ShaderLabWeb's public/assets directory: the teapot.obj and sphere.obj a project's scene uses "
                    "(without it that scene is skipped); also the OBJ cases' meshes when --meshes is not given");
    cmd->add_option("--bind", args.binds,
                    "NAME=SEMANTIC binds a shader variable to a scene quantity (ShaderLabWeb's attachment names, "
                    "e.g. \"Model Matrix\", \"Light Position\", case-insensitive); NAME=VALUE binds a constant "
                    "(true, 0.5, 1,0.5,0); NAME=EXPRESSION a product or quotient of semantics and numbers, left to "
                    "right, with an optional leading '-' and components (\"Light Position.x\", \"255*Object "
                    "Color\", \"-Light Direction\", \"Ambient*Object Color*Light Color\", \"Light Position/2\", "
                    "\"1/Shininess\"); a matrix times a vector or matrix is the matrix product (\"View Matrix*Light "
                    "Position\": a vec4 with w 1 for a position, 0 for a direction, whose xyz a vec3 takes; "
                    "\"Projection Matrix*View Matrix\"); Ambient, Diffuse or Specular fills a vec3 as a grey (material_specular=Specular). "
                    "Light semantics: \"View Light Position\"/\"View Light Direction\" (each case's light in eye "
                    "space), switches \"Directional Light?\", \"Point Light?\", \"Light Type\" (int: 0 point, 1 "
                    "directional), \"Light Position or Direction\" (vec4, w 1 or 0); an active switch makes every "
                    "case run, point and directional. STRUCT=Light (light=Light, lights[0]=Light) binds a light struct's "
                    "members by their names (position, direction, color, isDirectional, enabled, ...) and turns the "
                    "array's other elements off (0, false). A sampler takes a 1x1 float texture of a colour R,G,B[,A] "
                    "(exact: 0.5,0.5,1 is a flat normal map) or of a colour semantic (\"Object Color\"). "
                    "An attribute no mesh provides (a vertex colour: in vec3 aColor) takes a value every vertex reads, "
                    "set with glVertexAttrib4f: a constant (aColor=1,0.5,0; w = 1, a float attribute reads the first "
                    "number) or a colour semantic per case (aColor=\"Object Color\"); not an int or matrix attribute. "
                    "NAME is the GLSL name: aPos, light.position, weights (every element) or weights[1]")
        ->expected(1)  // one value per --bind, so that shader files after it stay positional
        ->allow_extra_args(false)
        ->take_all();
    cmd->add_option("--param", args.params,
                    "KEY=VALUE sets a scene parameter in every case (and the project's scene), for shaders that bake "
                    "constants in: ka, kd, ks, shininess, object_color (or material.ka, ...), light.color (X,Y,Z), "
                    "light.position, light.direction. light.position / light.direction make every case's light that "
                    "point / directional light (direction: towards the light), so point-light cases become "
                    "directional ones and the reverse. A key the task's model does not read is an error")
        ->expected(1)
        ->allow_extra_args(false)
        ->take_all();
    add_common_options(cmd, args.common, true);
    cmd->add_flag("--no-fix", args.no_fix,
                  "no repair search: by default a failing pair's small edits (normalize a read, swap reflect's "
                  "arguments, reverse a difference, ...) are rendered and judged again against the same references, "
                  "and an edit with which every case passes is shown as a fix");
    cmd->add_option("--fix-budget", args.fix_budget,
                    "case renders the repair search makes at most (default 150; each candidate edit is rendered and "
                    "judged on 2 or 3 failing cases, then on every case): a count, not a time, so its answer does "
                    "not depend on the machine's load. As a safety net it also stops at 80% of --timeout's CPU time "
                    "or after --timeout seconds of wall time, and then says so")
        ->check(CLI::PositiveNumber);
    // Hidden (an empty group): a test's knob, not a user's. A cap of a microsecond
    // stops every search before its first candidate, whatever the load.
    cmd->add_option("--fix-wall-cap", args.fix_wall_cap_s,
                    "the repair search's wall-time cap in seconds instead of --timeout's (for tests)")
        ->check(CLI::PositiveNumber)
        ->group("");
    cmd->add_option("--fix-out", args.fix_out,
                    "write the repaired shader pair (a verified fix) to DIR, with the student's file names");
    cmd->add_option("--precision", args.precision,
                    "browser (default): mediump and lowp run at highp, as desktop browsers run them, and a shader "
                    "that asks for them is also run as written and told whether it would pass at 16 bits (as phones "
                    "run it); as-written: the driver gets the shader unmodified (this llvmpipe evaluates mediump "
                    "and lowp at 16 bits)");
    cmd->add_option("--zero-init", args.zero_init,
                    "browser (default): locals, globals and stage outputs the shader declares without a value start "
                    "at 0, as WebGL (ANGLE) starts them, and a variable certainly read before it is written gets a "
                    "warning; as-written: the driver gets them uninitialised (this llvmpipe may drop what is "
                    "accumulated into one)");
    cmd->add_option("--sanitizer", args.sanitizer,
                    "on (default): each case is rendered once more with the student's pow, normalize, inversesqrt, "
                    "sqrt, log and log2 instrumented (GLSL ES 3.00 pairs); an undefined operation that decides "
                    "judged pixels fails the case with its line and the change to make; off: no such render")
        ->check(CLI::IsMember({"on", "off"}));
    cmd->add_option("--convention", args.convention,
                    "shaderlab (default): the sources as written; three: three.js ShaderMaterial, whose prelude "
                    "(modelMatrix, modelViewMatrix, projectionMatrix, viewMatrix, normalMatrix, cameraPosition, "
                    "isOrthographic; position, normal, uv; the GLSL ES 3.00 defines for attribute, varying, "
                    "gl_FragColor, texture2D) goes before each stage; three-raw: RawShaderMaterial, nothing added (a "
                    "stage without #version is GLSL ES 1.00); three-glsl3: RawShaderMaterial with glslVersion: "
                    "THREE.GLSL3, where three.js writes #version 300 es before each stage (a stage's own #version is "
                    "then an error, as in the browser). Under all three, three.js's names bind to their scene "
                    "quantities by default");
    cmd->add_option("--cross-check", args.cross_check,
                    "browser: also draw every case in headless Chromium's WebGL 2 (ANGLE on SwiftShader) and compare "
                    "its pixels with llvmpipe's; where they differ away from edges the case gets an "
                    "\"implementation-dependent\" warning (the verdict stays llvmpipe's). No Chromium: a message, not a failure")
        ->check(CLI::IsMember({"browser"}));
    cmd->add_option("--submission", args.submission,
                    "a submission folder instead of VERT FRAG / --project: exactly one *.vert and one *.frag, or a "
                    "shaderlab.json, or one ShaderLabWeb *.zip (as glint grade classifies them)");
}

CheckArgs parse_check_arguments(const std::vector<std::string>& args) {
    CLI::App app{"glint check"};
    CheckArgs out;
    add_check_options(&app, out);
    if (const auto why = unknown_check_option(app, args)) throw CheckUsageError(*why);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 consumes from the back
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        throw CheckUsageError(e.what());
    }
    return out;
}

}  // namespace glint
