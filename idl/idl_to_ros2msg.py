#!/usr/bin/env python3
"""ROS 2 .msg definitions of the structs in idl/, for recordings (MCAP schema encoding `ros2msg`).

Writes one C++ source with, per struct, its DDS type name, its ROS 2 name (`pkg/msg/Name`) and its
definition text with every dependency appended the way rosbag2 concatenates them (a line of 80 '=',
then `MSG: pkg/Name` and that type's text). The IDL files stay the one source of the message types:
this reads the subset they use (nested modules, @final structs, `X_Constants` modules of consts,
primitive / scoped / sequence<> fields, // comments) and fails loudly on anything else.

usage: idl_to_ros2msg.py OUT.cpp IDL...
"""
import re
import sys

PRIMITIVES = {
    "boolean": "bool", "octet": "byte", "char": "char", "int8": "int8", "uint8": "uint8",
    "int16": "int16", "uint16": "uint16", "int32": "int32", "uint32": "uint32", "int64": "int64",
    "uint64": "uint64", "float": "float32", "double": "float64", "string": "string",
}
SEPARATOR = "=" * 80


def strip_trailing_underscore(name):
    return name[:-1] if name.endswith("_") else name


def parse(path, structs, constants):
    scope = []  # open modules and structs: ("module", name) / ("struct", name)
    for number, raw in enumerate(open(path, encoding="utf-8"), 1):
        line, _, comment = raw.partition("//")
        line, comment = line.strip(), comment.strip()
        where = f"{path}:{number}"
        if not line or line.startswith("#"):
            continue
        for token in re.findall(r"module\s+\w+\s*\{|@final\s+struct\s+\w+\s*\{|\}\s*;|[^;{}]+;", line):
            token = token.strip()
            if token.startswith("module"):
                scope.append(("module", token.split()[1].rstrip("{")))
            elif "struct" in token:
                name = token.split()[2].rstrip("{")
                package = scope[0][1]
                structs[name_key(scope, name)] = {"package": package, "name": strip_trailing_underscore(name),
                                                  "fields": [], "where": where}
                scope.append(("struct", name))
            elif token.startswith("}"):
                if not scope:
                    sys.exit(f"{where}: unbalanced '}}'")
                scope.pop()
            elif scope and scope[-1][0] == "struct":
                field_of(scope, token, comment, where, structs)
            elif scope and scope[-1][1].endswith("_Constants"):
                const = re.fullmatch(r"const\s+(\w+)\s+(\w+)\s*=\s*([^;]+);", token)
                if not const or const.group(1) not in PRIMITIVES:
                    sys.exit(f"{where}: unsupported constant '{token}'")
                owner = scope[-1][1][: -len("_Constants")]
                line_text = f"{PRIMITIVES[const.group(1)]} {const.group(2)}={const.group(3).strip()}"
                constants.setdefault((scope[0][1], owner), []).append((line_text, comment))
            else:
                sys.exit(f"{where}: unsupported IDL '{token}'")
    if scope:
        sys.exit(f"{path}: unclosed scope {scope}")


def name_key(scope, name):
    return "::".join([s[1] for s in scope] + [name])


def field_of(scope, token, comment, where, structs):
    match = re.fullmatch(r"(sequence<\s*([\w:]+)\s*>|[\w:]+)\s+(\w+)\s*;", token)
    if not match:
        sys.exit(f"{where}: unsupported field '{token}'")
    element = match.group(2) or match.group(1)
    structs[name_key(scope[:-1], scope[-1][1])]["fields"].append(
        {"type": element, "sequence": match.group(2) is not None, "name": match.group(3), "comment": comment,
         "scope": [s[1] for s in scope[:-1]], "where": where})


def resolve(field, structs):
    """ROS 2 type of a field's element and, for a struct, its key in `structs`."""
    if field["type"] in PRIMITIVES:
        return PRIMITIVES[field["type"]], None
    candidates = [field["type"]] if "::" in field["type"] else [
        "::".join(field["scope"] + [field["type"]])]
    for key in candidates:
        if key in structs:
            s = structs[key]
            return f"{s['package']}/{s['name']}", key
    sys.exit(f"{field['where']}: unknown type '{field['type']}'")


def own_text(key, structs, constants):
    s = structs[key]
    lines = []
    for text, comment in constants.get((s["package"], s["name"]), []):
        lines.append(text + (f"  # {comment}" if comment else ""))
    for f in s["fields"]:
        ros_type, _ = resolve(f, structs)
        text = f"{ros_type}{'[]' if f['sequence'] else ''} {f['name']}"
        lines.append(text + (f"  # {f['comment']}" if f["comment"] else ""))
    return "\n".join(lines) + "\n"


def dependencies(key, structs, seen, order):
    for f in structs[key]["fields"]:
        _, dep = resolve(f, structs)
        if dep and dep not in seen:
            seen.add(dep)
            order.append(dep)
            dependencies(dep, structs, seen, order)


def full_text(key, structs, constants):
    text = own_text(key, structs, constants)
    order = []
    dependencies(key, structs, {key}, order)
    for dep in order:
        s = structs[dep]
        text += f"{SEPARATOR}\nMSG: {s['package']}/{s['name']}\n" + own_text(dep, structs, constants)
    return text


def cpp_string(text):
    return "R\"ros2msg(" + text + ")ros2msg\""


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    structs, constants = {}, {}
    for path in sys.argv[2:]:
        parse(path, structs, constants)
    rows = []
    for key in sorted(structs):
        s = structs[key]
        rows.append(f"    {{\"{key}\", \"{s['package']}/msg/{s['name']}\",\n     {cpp_string(full_text(key, structs, constants))}}},")
    with open(sys.argv[1], "w", encoding="utf-8") as out:
        out.write("// Generated by idl/idl_to_ros2msg.py from idl/*.idl. Do not edit.\n")
        out.write("#include <sonoservo/msgs/ros2_schema.hpp>\n\nnamespace sonoservo::msgs {\n\n")
        out.write("const std::vector<Ros2Schema>& ros2Schemas() {\n  static const std::vector<Ros2Schema> schemas{\n")
        out.write("\n".join(rows))
        out.write("\n  };\n  return schemas;\n}\n\n}  // namespace sonoservo::msgs\n")


if __name__ == "__main__":
    main()
