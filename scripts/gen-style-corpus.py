#!/usr/bin/env python3
"""Writes the corpus shaders of issue 9: every task's model written the ways real
students write it (mediump and lowp in GLSL ES 1.00 and 3.00, vec4 uniforms, a
mat4 normal matrix, a headlight, component and derived bindings, a diffuse map
bound to white, three.js ShaderMaterial and RawShaderMaterial), each correct
(tests/corpus/<task>/valid/<style>-...) and with one planted mistake
(tests/corpus/<task>/buggy/<style>-...), plus one textured shader per task left
unbound (tests/corpus/<task>/unbound/texture-...: "cannot check", exit 5).

The files are committed; rerun this script after changing it:
    python3 scripts/gen-style-corpus.py
"""
import pathlib
import textwrap

ROOT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "corpus"
TASKS = ["lambert", "gouraud", "phong", "blinn-phong", "flat"]
SPECULAR = {"gouraud", "phong", "blinn-phong", "flat"}


class Style:
    """How one style names and declares things. `glsl`: 300, 100, three (ShaderMaterial), raw (RawShaderMaterial)."""

    def __init__(self, name, glsl="300", precision="highp", **kw):
        self.name = name
        self.glsl = glsl
        self.precision = precision
        self.vec4 = kw.get("vec4", False)
        self.mat4_normal = kw.get("mat4_normal", None)  # the mat4 uniform's name
        self.headlight = kw.get("headlight", None)      # "semantic" or "param"
        self.derived = kw.get("derived", False)
        self.texture = kw.get("texture", False)
        self.view_space = kw.get("view_space", False)
        self.qualifiers = kw.get("qualifiers", False)   # lowp/mediump on declarations, not a precision statement
        self.comment = kw.get("comment", "")
        self.args = []

    # --- the GLSL dialect -------------------------------------------------
    @property
    def three(self):
        return self.glsl in ("three", "raw")

    def header(self, stage):
        out = []
        if self.glsl in ("300", "raw"):
            out.append("#version 300 es")
        elif self.glsl == "100":
            out.append("#version 100")
        return out

    def attr(self):
        return {"300": "in", "raw": "in", "100": "attribute", "three": None}[self.glsl]

    def vary_out(self):
        return "out" if self.glsl in ("300", "raw") else "varying"

    def vary_in(self):
        return "in" if self.glsl in ("300", "raw") else "varying"

    def frag_out(self):
        return "fragColor" if self.glsl in ("300", "raw") else "gl_FragColor"

    def tex(self):
        return "texture" if self.glsl in ("300", "raw") else "texture2D"

    def prec_line(self):
        if self.qualifiers:
            return ["precision highp float;"]
        return [f"precision {self.precision} float;"]

    def q(self, what):
        """A precision qualifier on a declaration, in the qualifier styles."""
        return f"{what} " if self.qualifiers else ""

    # --- names -------------------------------------------------------------
    def pos_attr(self):
        return "position" if self.three else "vertexPosition"

    def normal_attr(self):
        return "normal" if self.three else "vertexNormal"

    def uv_attr(self):
        return "uv" if self.three else "vertexTextureCoordinates"

    def m(self):
        return "modelMatrix" if self.three else "mMatrix"

    def v(self):
        return "viewMatrix" if self.three else "vMatrix"

    def p(self):
        return "projectionMatrix" if self.three else "pMatrix"


def bind(style, name, semantic):
    style.args += ["--bind", f"{name}={semantic}"]


def inputs(style, task):
    """Declarations and expressions of the light and material, in the style's own names."""
    decl, e = [], {}
    t3 = style.three
    vec3 = "vec4" if style.vec4 else "vec3"
    sw = ".xyz" if style.vec4 else ""
    swc = ".rgb" if style.vec4 else ""
    lowc = style.q("lowp")
    medp = style.q("mediump")

    # The light.
    if style.headlight == "semantic":
        decl.append(f"uniform {medp}vec3 headlightPosition; // the light sits on the camera")
        bind(style, "headlightPosition", "Headlight Position")
        e["lpos"], e["ldir"], e["directional"] = "headlightPosition", None, None
    elif style.headlight == "param":
        # The shader lights from its camera; --param moves each case's light there.
        style.args += ["--param", "light.position=camera"]
        e["lpos"], e["ldir"], e["directional"] = "CAMERA", None, None
    elif style.derived:
        decl += ["uniform float lightX;", "uniform float lightY;", "uniform float lightZ;",
                 "uniform vec3 lightDirFromLight; // points from the light into the scene",
                 "uniform bool directionalLight;"]
        for c in "XYZ":
            bind(style, f"light{c}", f"Light Position.{c.lower()}")
        bind(style, "lightDirFromLight", "-Light Direction")
        e["lpos"], e["ldir"], e["directional"] = "vec3(lightX, lightY, lightZ)", "-lightDirFromLight", "directionalLight"
    elif t3:
        decl += [f"uniform vec3 uLightPosition;", "uniform vec3 uLightDirection;", "uniform bool uDirectional;"]
        bind(style, "uLightPosition", "Light Position")
        bind(style, "uLightDirection", "Light Direction")
        bind(style, "uDirectional", "Directional Light?")
        e["lpos"], e["ldir"], e["directional"] = "uLightPosition", "uLightDirection", "uDirectional"
    else:
        decl += [f"uniform {medp}{vec3} lightPosition;", f"uniform {medp}{vec3} lightDirection;",
                 "uniform bool directionalLight;"]
        e["lpos"], e["ldir"], e["directional"] = f"lightPosition{sw}", f"lightDirection{sw}", "directionalLight"

    # Colours.
    if style.derived:
        decl.append("uniform vec3 objectColor255; // the colour picker's 0-255 values")
        bind(style, "objectColor255", "255*Object Color")
        e["ocol"] = "(objectColor255 / 255.0)"
    elif t3:
        decl.append("uniform vec3 uColor;")
        bind(style, "uColor", "Object Color")
        e["ocol"] = "uColor"
    else:
        decl.append(f"uniform {lowc}{vec3} objectColor;")
        e["ocol"] = f"objectColor{swc}"
    if task != "lambert":
        if t3:
            decl.append("uniform vec3 uLightColor;")
            bind(style, "uLightColor", "Light Color")
            e["lcol"] = "uLightColor"
        else:
            decl.append(f"uniform {lowc}{vec3} lightColor;")
            e["lcol"] = f"lightColor{swc}"
        if style.derived:
            decl.append("uniform vec3 ambientColor; // ka * objectColor * lightColor, premultiplied")
            bind(style, "ambientColor", "Ambient*Object Color*Light Color")
        elif t3:
            decl.append("uniform float uKa;")
            bind(style, "uKa", "Ambient")
        else:
            decl.append("uniform float ka;")
        if t3:
            decl += ["uniform float uKd;", "uniform float uKs;", "uniform float uShininess;"]
            bind(style, "uKd", "Diffuse")
            bind(style, "uKs", "Specular")
            bind(style, "uShininess", "Shininess")
            e.update(ka="uKa", kd="uKd", ks="uKs", s="uShininess")
        else:
            decl += ["uniform float kd;", "uniform float ks;", "uniform float shininess;"]
            e.update(ka="ka", kd="kd", ks="ks", s="shininess")
    # The camera, for the specular tasks (three.js's prelude declares cameraPosition).
    if task in SPECULAR or style.headlight == "param":
        if style.view_space:
            e["cam"] = "vec3(0.0)"
        elif style.glsl == "three":
            e["cam"] = "cameraPosition"
        elif style.vec4:
            decl.append("uniform vec4 cameraPosition;")
            e["cam"] = "cameraPosition.xyz"
        else:
            decl.append(f"uniform {medp}vec3 cameraPosition;")
            e["cam"] = "cameraPosition"
    if e.get("lpos") == "CAMERA":
        e["lpos"] = e["cam"]
    if style.texture:
        decl.append("uniform sampler2D diffuseMap;")
        style.args += ["--bind", "diffuseMap=1,1,1"]
    return decl, e


def light_vector(style, e, p, bug):
    sign_pt = f"normalize({p} - {e['lpos']})" if bug == "light-reversed" else f"normalize({e['lpos']} - {p})"
    lpos = e["lpos"]
    ldir = e["ldir"]
    if style.view_space:
        vm = style.v()
        pt_src = f"(({vm} * vec4({lpos}, 1.0)).xyz)"
        sign_pt = (f"normalize({p} - {pt_src})" if bug == "light-reversed" else f"normalize({pt_src} - {p})")
        if ldir:
            ldir = f"mat3({vm}) * {ldir}" if bug != "light-not-in-view-space" else ldir
        if bug == "light-not-in-view-space":
            sign_pt = f"normalize({lpos} - {p})"
    if ldir is None:
        return [f"vec3 l = {sign_pt};"]
    if bug == "light-reversed":
        d = f"normalize(-({ldir}))"
    elif bug == "direction-not-negated":
        d = f"normalize({ldir[1:] if ldir.startswith('-') else ldir})"
    else:
        d = f"normalize({ldir})"
    head = f"vec3 l = {e['directional']} "
    return [f"{head}? {d}", " " * len(head) + f": {sign_pt};"]


def shading(style, task, e, p, n, bug, out, tex_expr=None):
    """The lighting model, per task, as statements; the result goes to `out` (vec3)."""
    lines = []
    lines += light_vector(style, e, p, bug)
    ocol = e["ocol"]
    if tex_expr:
        lines.append(f"vec3 albedo = {ocol} * {tex_expr};")
        ocol = "albedo"
    if task == "lambert":
        lines.append(f"float diffuse = clamp(dot({n}, l), 0.0, 1.0);")
        lines.append(f"{out} = {ocol} * diffuse;")
        return lines
    cam = e["cam"]
    view = f"normalize({p} - {cam})" if bug == "view-reversed" else f"normalize({cam} - {p})"
    if cam == "vec3(0.0)":  # view space: the camera is the origin
        view = f"normalize({p})" if bug == "view-reversed" else f"normalize(-{p})"
    lines.append(f"vec3 v = {view};")
    lines.append(f"float diffuse = {e['kd']} * clamp(dot({n}, l), 0.0, 1.0);")
    if task in ("phong", "gouraud"):
        lines.append(f"vec3 r = reflect(-l, {n});")
        lines.append(f"float specular = {e['ks']} * pow(clamp(dot(r, v), 0.0, 1.0), {e['s']});")
    else:
        lines.append("vec3 h = normalize(l + v);")
        lines.append(f"float specular = {e['ks']} * pow(clamp(dot({n}, h), 0.0, 1.0), {e['s']});")
    lcol = e["lcol"]
    if style.derived:
        amb = "ambientColor" if not tex_expr else f"ambientColor * {tex_expr}"
        lines.append(f"{out} = {amb} + diffuse * {ocol} * {lcol} + specular * {lcol};")
    else:
        lines.append(f"{out} = ({e['ka']} + diffuse) * {ocol} * {lcol} + specular * {lcol};")
    return lines


def normal_transform(style, bug, args_normal):
    """The expression that takes the vertex normal to world (or view) space, and declarations it needs."""
    na = style.normal_attr()
    if style.view_space:
        return [], f"normalMatrix * {na}"
    if bug == "normal-model-matrix":
        return [], f"mat3({style.m()}) * {na}"
    if style.mat4_normal:
        bind(style, style.mat4_normal, "Normal Matrix")
        if style.mat4_normal == "u_worldInverseTranspose":
            return [f"uniform mat4 {style.mat4_normal};"], f"({style.mat4_normal} * vec4({na}, 0.0)).xyz"
        return [f"uniform mat4 {style.mat4_normal};"], f"mat3({style.mat4_normal}) * {na}"
    if style.glsl == "100":
        bind(style, "normalMatrix", "Normal Matrix")
        return ["uniform mat3 normalMatrix; // ES 1.00 has no inverse()"], f"normalMatrix * {na}"
    return [], f"transpose(inverse(mat3({style.m()}))) * {na}"


def indent(lines, n=4):
    return [(" " * n + l) if l else "" for l in lines]


def make(task, style, bug):
    style.args = []
    if style.glsl == "three":
        style.args += ["--convention", "three"]
    elif style.glsl == "raw":
        style.args += ["--convention", "three-raw"]
    decl, e = inputs(style, task)
    flat = task == "flat"
    gouraud = task == "gouraud"
    pvar = "vViewPosition" if style.view_space else ("vWorldPosition" if style.three else "worldPosition")
    nvar = "vNormal" if style.three else "worldNormal"
    reduced = style.precision != "highp" or style.qualifiers

    # ---- vertex shader ----
    vs = style.header("vertex")
    if style.comment:
        vs += ["// " + l for l in textwrap.wrap(style.comment, 90)]
    if reduced and not style.qualifiers:
        vs.append(f"precision {style.precision} float;")
    if style.attr():
        vs.append(f"{style.attr()} vec3 {style.pos_attr()};")
        if not flat:
            vs.append(f"{style.attr()} vec3 {style.normal_attr()};")
        if style.texture:
            vs.append(f"{style.attr()} vec2 {style.uv_attr()};")
    if style.glsl != "three":
        if style.view_space:
            vs += ["uniform mat4 modelViewMatrix;", "uniform mat4 projectionMatrix;"]
            if not flat:
                vs.append("uniform mat3 normalMatrix;")
            if gouraud:
                vs.append("uniform mat4 viewMatrix;")
        else:
            vs += [f"uniform mat4 {style.m()};", f"uniform mat4 {style.v()};", f"uniform mat4 {style.p()};"]
    ndecl, nexpr = ([], None) if flat else normal_transform(style, bug, None)
    vs += ndecl
    if gouraud:
        vs += decl
    vs.append("")
    if gouraud:
        vs.append(f"{style.vary_out()} vec3 vColor;")
    else:
        vs.append(f"{style.vary_out()} vec3 {pvar};")
        if not flat:
            vs.append(f"{style.vary_out()} vec3 {nvar};")
    if style.texture:
        vs.append(f"{style.vary_out()} vec2 vUv;")
    vs += ["", "void main() {"]
    body = []
    if style.view_space:
        body.append(f"vec4 viewPos = modelViewMatrix * vec4({style.pos_attr()}, 1.0);")
        pos_expr, clip = "viewPos.xyz", f"projectionMatrix * viewPos"
    else:
        body.append(f"vec4 worldPos = {style.m()} * vec4({style.pos_attr()}, 1.0);")
        pos_expr, clip = "worldPos.xyz", f"{style.p()} * {style.v()} * worldPos"
    if gouraud:
        body.append(f"vec3 p = {pos_expr};")
        body.append(f"vec3 n = normalize({nexpr});")
        body += shading(style, task, e, "p", "n", bug, "vColor")
    else:
        body.append(f"{pvar} = {pos_expr};")
        if not flat:
            body.append(f"{nvar} = {nexpr};")
    if style.texture:
        body.append(f"vUv = {style.uv_attr()};")
    body.append(f"gl_Position = {clip};")
    vs += indent(body) + ["}"]

    # ---- fragment shader ----
    fs = style.header("fragment")
    if flat and style.glsl == "100":
        fs.append("#extension GL_OES_standard_derivatives : enable")
    fs += style.prec_line()
    fs.append("")
    if gouraud:
        fs.append(f"{style.vary_in()} vec3 vColor;")
        if style.texture:
            fs += [f"{style.vary_in()} vec2 vUv;", "uniform sampler2D diffuseMap;"]
    else:
        fs.append(f"{style.vary_in()} {style.q('highp')}vec3 {pvar};")
        if not flat:
            fs.append(f"{style.vary_in()} vec3 {nvar};")
        if style.texture:
            fs.append(f"{style.vary_in()} vec2 vUv;")
        if style.view_space:
            fs.append("uniform mat4 viewMatrix;")
        fs += decl
    if style.glsl in ("300", "raw"):
        fs.append("out vec4 fragColor;")
    fs += ["", "void main() {"]
    body = []
    tex_expr = f"{style.tex()}(diffuseMap, vUv).rgb" if style.texture else None
    if gouraud:
        col = "vColor" if not tex_expr else f"vColor * {tex_expr}"
        body.append(f"{style.frag_out()} = vec4({col}, 1.0);")
    else:
        if flat:
            cross = (f"cross(dFdy({pvar}), dFdx({pvar}))" if bug == "face-normal-flipped"
                     else f"cross(dFdx({pvar}), dFdy({pvar}))")
            body.append(f"vec3 n = normalize({cross});")
        else:
            body.append(f"vec3 n = normalize({nvar});")
        body.append(f"vec3 p = {pvar};")
        body.append("vec3 color;")
        body += shading(style, task, e, "p", "n", bug, "color", tex_expr)
        body.append(f"{style.frag_out()} = vec4(color, 1.0);")
    fs += indent(body) + ["}"]
    return "\n".join(vs) + "\n", "\n".join(fs) + "\n", list(style.args)


def styles():
    return [
        Style("mediump-es300", "300", "mediump",
              comment="WebGL 2 tutorial style: mediump, as most templates declare it."),
        Style("mediump-es100", "100", "mediump",
              comment="WebGL 1 style (attribute/varying, gl_FragColor) at the tutorials' mediump."),
        Style("lowp-es100", "100", "lowp", comment="GLSL ES 1.00 with lowp floats."),
        Style("lowp-es300", "300", "highp", qualifiers=True,
              comment="Colours declared lowp, positions mediump, per declaration."),
        Style("vec4-uniforms", "300", vec4=True,
              comment="Positions, directions and colours handed in as vec4 uniforms."),
        Style("mat4-normal-matrix", "300", mat4_normal="normalMatrix",
              comment="The normal matrix as a mat4 uniform (inverse-transpose of the model matrix)."),
        Style("mat4-world-inverse-transpose", "300", mat4_normal="u_worldInverseTranspose",
              comment="WebGL2 Fundamentals' u_worldInverseTranspose, applied to vec4(normal, 0)."),
        Style("headlight", "300", headlight="semantic", comment="A headlight: the light sits on the camera."),
        Style("headlight-camera", "300", headlight="param",
              comment="Lit from the camera position itself (checked with --param light.position=camera)."),
        Style("derived-bindings", "300", derived=True,
              comment="The light position as three floats, the colour in 0-255, the light direction pointing "
                      "away from the light and a premultiplied ambient colour."),
        Style("texture-white", "300", texture=True,
              comment="A diffuse map multiplies the object colour (checked with a white texture)."),
        Style("three-material", "three", comment="three.js ShaderMaterial: the prelude declares the built-ins."),
        Style("three-raw", "raw", view_space=True,
              comment="three.js RawShaderMaterial, lit in view space with three's normalMatrix."),
    ]


def bug_for(task, style):
    if style.view_space:
        return "light-not-in-view-space"
    if style.derived:
        return "direction-not-negated" if task != "flat" else "light-reversed"
    if style.name.startswith("mat4") and task != "flat":
        return "normal-model-matrix"
    if task == "flat" and style.name.startswith(("lowp", "mat4")):
        return "face-normal-flipped"
    if task in SPECULAR and style.name.startswith(("mediump-es100", "vec4", "three-material")):
        return "view-reversed"
    return "light-reversed"


def write(dir, vert, frag, args):
    dir.mkdir(parents=True, exist_ok=True)
    (dir / "shader.vert").write_text(vert)
    (dir / "shader.frag").write_text(frag)
    if args:
        (dir / "args.txt").write_text("\n".join(args) + "\n")
    elif (dir / "args.txt").exists():
        (dir / "args.txt").unlink()


def main():
    for task in TASKS:
        for style in styles():
            if style.headlight == "param" and task == "lambert":
                continue  # Lambert's shader has no camera position to light from
            write(ROOT / task / "valid" / style.name, *make(task, style, None))
            bug = bug_for(task, style)
            write(ROOT / task / "buggy" / f"{style.name}-{bug}", *make(task, style, bug))
        # The diffuse-map shader with nothing bound to its sampler: "cannot check".
        tex = [s for s in styles() if s.texture][0]
        vert, frag, args = make(task, tex, None)
        args = [a for a in args if a not in ("--bind", "diffuseMap=1,1,1")]
        write(ROOT / task / "unbound" / "texture-unbound-sampler", vert, frag, args)


if __name__ == "__main__":
    main()
