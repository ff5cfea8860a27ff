#!/usr/bin/env python3
"""Fills unfinished messages of a Qt .ts file from a JSON object {source text: translation}.

For a plural message (numerus="yes") the translation is a list with one string per plural form
of the language (German: singular, plural; Chinese: one form).

Maintainer tool: run `cmake --build build/test --target update_translations` to collect new
strings, then `scripts/fill-translations.py translations/retrace_de.ts de.json`. Lists the
messages that are still unfinished afterwards and exits 1 if there are any.
"""
import json
import sys
import xml.etree.ElementTree as ET


def main() -> int:
    ts_path, json_path = sys.argv[1], sys.argv[2]
    with open(json_path, encoding="utf-8") as f:
        pairs = json.load(f)
    tree = ET.parse(ts_path)
    missing = []
    for message in tree.getroot().iter("message"):
        source = message.findtext("source")
        translation = message.find("translation")
        if translation is None:
            translation = ET.SubElement(message, "translation")
        forms = translation.findall("numerusform")
        if message.get("numerus") == "yes":
            empty = not forms or any(not (form.text or "").strip() for form in forms)
            if translation.get("type") == "unfinished" or empty:
                value = pairs.get(source)
                if isinstance(value, str):
                    value = [value]
                if isinstance(value, list) and len(value) == len(forms) and all(value):
                    for form, text in zip(forms, value):
                        form.text = text
                    translation.attrib.pop("type", None)
                else:
                    missing.append(source)
            continue
        if translation.get("type") == "unfinished" or not (translation.text or "").strip():
            if isinstance(pairs.get(source), str) and pairs[source]:
                translation.text = pairs[source]
                translation.attrib.pop("type", None)
            else:
                missing.append(source)
    tree.write(ts_path, encoding="utf-8", xml_declaration=True)
    with open(ts_path, encoding="utf-8") as f:
        body = f.read()
    body = body.replace("<?xml version='1.0' encoding='utf-8'?>",
                        '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>', 1)
    with open(ts_path, "w", encoding="utf-8") as f:
        f.write(body if body.endswith("\n") else body + "\n")
    for source in missing:
        print(f"{ts_path}: unfinished: {source!r}")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
