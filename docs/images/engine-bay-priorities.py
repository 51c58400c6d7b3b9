# Recipe of docs/images/engine-bay-priorities.png (see docs/router.md, "Fig. 7(a)").
# usage: engine-bay-priorities.py OUT.html LENGTH_DIR CLEARANCE_DIR SEGMENTS_DIR (flexroute route outputs)
"""Composes one viewer.html showing three flexroute routes in solid colours (red: length priority,
green: clearance priority, blue: segment priority, as in the paper's Fig. 7(a))."""
import base64, json, re, struct, sys
out, dirs = sys.argv[1], sys.argv[2:5]
names = ["length priority (red)", "clearance priority (green)", "segment priority (blue)"]
fractions = [0.0, 0.75, 1.0]  # positions on the viewer's clearance ramp: red, green, blue
pattern = re.compile(r'(<script type="application/json" id="flexroute-data">)(.*?)(</script>)', re.S)
base = open(dirs[0] + "/viewer.html").read()
data = json.loads(pattern.search(base).group(2))
components = []
for d, name, f in zip(dirs, names, fractions):
    c = json.loads(pattern.search(open(d + "/viewer.html").read()).group(2))["components"][0]
    n = len(base64.b64decode(c["clearance"])) // 4
    c["clearance"] = base64.b64encode(struct.pack("<%df" % n, *([f * data["rampFull"]] * n))).decode()
    c["name"] = name
    components.append(c)
data["components"] = components
html = base[:pattern.search(base).start(2)] + json.dumps(data) + base[pattern.search(base).end(2):]
html = html.replace("var translucent = data.components.length > 1 && index === 0;", "var translucent = false;")
open(out, "w").write(html)
