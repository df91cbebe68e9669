extends SceneTree
# delta19 in the engine, built from nodes and from examples/mechanisms/delta19.json, along 1000
# physics frames of the reference forward trajectory: every link's global transform against the C
# library's poses for the same drives (delta19_reference.bin, written by kj_godot_reference),
# and converged on every frame. Exits non-zero on any difference.
#
# Tolerances. Godot 3 keeps a Transform in 32-bit floats, so the file-built mechanism's transforms
# are the library's doubles rounded once: within half a float step, 3e-8 for values in [0.5, 1) (no
# body of delta19 is 1 m from its base), and FILE_TOLERANCE is one step, 6e-8 (measured: 29.8 nm).
# The node-built one is given its anchors, axes and poses through Vector3 and Transform too, each
# rounded by up to 3e-8 m, and the linkage carries such errors into the poses a few times over; one
# of its links is nested under another and scaled, so Godot keeps its transform relative to its
# parent link, two more float products: NODE_TOLERANCE is 5e-7 m, 5e-7 in the rotation's entries
# (measured: 52 nm with every link a child of the mechanism, 244 nm with the nested one).
const Mechanism = preload("res://addons/kinematic_joints/kinematic_mechanism.gd")
const Link = preload("res://addons/kinematic_joints/kinematic_link.gd")
const Joint = preload("res://addons/kinematic_joints/kinematic_joint.gd")

const FRAMES := 1000
const FILE_TOLERANCE := 6e-8
const NODE_TOLERANCE := 5e-7
# The moving base: the mechanism node turned and carried along a line, so each link's global
# transform is the base's times the library's pose, which Godot forms in 32-bit floats from terms up
# to 3 m: two float steps at 2 to 4 m (2.4e-7 each), 5e-7 (measured: 205 nm).
const MOVED_TOLERANCE := 5e-7
const SCALED_LINK := "tcp" # built from nodes scaled along its own axes: the scale is kept, the pose is rigid
const LINK_SCALE := Vector3(2.0, 1.0, 0.5)
const NESTED_LINK := "tcp" # built from nodes as a child of NESTED_UNDER: a link below another link
const NESTED_UNDER := "tele_inner"

var reference_frames := []
var drive_count := 0
var body_count := 0
var from_file
var from_nodes
var moved
var frame := 0
var failures := 0
var worst := {"file": 0.0, "nodes": 0.0, "moved": 0.0}
var finished := false


func _initialize() -> void:
	if not _read_reference("res://delta19_reference.bin"):
		_finish()
		return
	from_file = Mechanism.new()
	from_file.name = "delta19_from_file"
	from_file.mechanism_file = "res://delta19.json"
	root.add_child(from_file)
	from_nodes = _delta19_from_nodes("res://delta19.json")
	root.add_child(from_nodes)
	moved = Mechanism.new()
	moved.name = "delta19_on_a_moving_base"
	moved.mechanism_file = "res://delta19.json"
	moved.transform = _base(0)
	root.add_child(moved)
	for mechanism in [from_file, from_nodes, moved]:
		_expect(mechanism.built, "%s did not build" % mechanism.name)
		if mechanism.built:
			_expect(mechanism.links.size() == body_count, "%s: %d bodies, the library's file has %d" % [mechanism.name, mechanism.links.size(), body_count])
			_expect(mechanism.native.active_joints().size() == drive_count, "%s: not %d active joints" % [mechanism.name, drive_count])
	if failures > 0:
		_finish()


func _iteration(_delta: float) -> bool:
	if finished:
		return true
	if frame > 0:
		_compare(from_file, frame - 1, FILE_TOLERANCE, "file")
		_compare(from_nodes, frame - 1, NODE_TOLERANCE, "nodes")
		_compare(moved, frame - 1, MOVED_TOLERANCE, "moved")
	if frame == FRAMES or failures > 0:
		_finish()
		return true
	var drives: Array = reference_frames[frame]["drives"]
	from_file.drives = drives
	from_nodes.drives = drives
	moved.drives = drives
	moved.transform = _base(frame)
	frame += 1
	return false


func _compare(mechanism, k: int, tolerance: float, label: String) -> void:
	var expected: Dictionary = reference_frames[k]
	if not mechanism.converged:
		_expect(false, "%s: frame %d did not converge (%s)" % [mechanism.name, k, mechanism.report])
		return
	_expect(expected["converged"], "the C library did not converge at frame %d" % k)
	var base: Transform = mechanism.global_transform
	for b in range(body_count):
		var t: Transform = mechanism.links[b].global_transform
		var want := _composed(base, expected["bodies"][b])
		var scale := LINK_SCALE if mechanism == from_nodes and mechanism.links[b].name == SCALED_LINK else Vector3.ONE
		var error := 0.0
		for r in range(3):
			for c in range(3):
				error = max(error, abs(t.basis[c][r] / scale[c] - want[3 * r + c]))
		for r in range(3):
			error = max(error, abs(t.origin[r] - want[9 + r]))
		worst[label] = max(worst[label], error)
		if error > tolerance:
			_expect(false, "%s: frame %d body %s is %.1f nm from the C library's pose (tolerance %.1f nm)" % [mechanism.name, k, mechanism.links[b].name, error * 1e9, tolerance * 1e9])
			return


# The base's transform times a pose (rotation rows, origin) in 64-bit arithmetic: the base's
# entries are floats, the product is not rounded to them.
func _composed(base: Transform, e: Array) -> Array:
	var out := []
	for r in range(3):
		for c in range(3):
			var sum := 0.0
			for j in range(3):
				sum += base.basis[j][r] * e[3 * j + c]
			out.append(sum)
	for r in range(3):
		var sum: float = base.origin[r]
		for j in range(3):
			sum += base.basis[j][r] * e[9 + j]
		out.append(sum)
	return out


func _read_reference(path: String) -> bool:
	var file := File.new()
	if file.open(path, File.READ) != OK:
		return _expect(false, "cannot read %s" % path)
	var frames := int(file.get_double())
	drive_count = int(file.get_double())
	body_count = int(file.get_double())
	if frames < FRAMES:
		return _expect(false, "%s holds %d frames, %d wanted" % [path, frames, FRAMES])
	for _k in range(FRAMES):
		var drives := []
		for _i in range(drive_count):
			drives.append(file.get_double())
		var converged := file.get_double() == 1.0
		var bodies := []
		for _b in range(body_count):
			var values := []
			for _j in range(12):
				values.append(file.get_double())
			bodies.append(values)
		reference_frames.append({"drives": drives, "converged": converged, "bodies": bodies})
	file.close()
	return true


# The mechanism the JSON file describes, made of nodes: a KinematicLink per body at its pose and a
# KinematicJoint per joint, converted from the file's millimetres here (not by the addon).
func _delta19_from_nodes(path: String):
	var file := File.new()
	file.open(path, File.READ)
	var parsed := JSON.parse(file.get_as_text())
	file.close()
	var description: Dictionary = parsed.result
	var mechanism = Mechanism.new()
	mechanism.name = "delta19_from_nodes"
	for body in description["bodies"]:
		var link = Link.new()
		link.name = body["name"]
		link.fixed = body.get("fixed", false)
		var q: Array = body["rotation"]
		var p: Array = body["position"]
		var scale := LINK_SCALE if body["name"] == SCALED_LINK else Vector3.ONE
		link.transform = Transform(Basis(Quat(q[0], q[1], q[2], q[3])) * Basis().scaled(scale), Vector3(p[0], p[1], p[2]) / 1000.0)
		mechanism.add_child(link)
	var nested: Spatial = mechanism.get_node(NESTED_LINK)
	var parent: Spatial = mechanism.get_node(NESTED_UNDER)
	mechanism.remove_child(nested)
	nested.transform = parent.transform.affine_inverse() * nested.transform
	parent.add_child(nested)
	for description_joint in description["joints"]:
		var joint = Joint.new()
		joint.name = description_joint["name"]
		joint.type = description_joint["type"]
		joint.body_a = NodePath("../" + _path_of(description_joint["body_a"]))
		joint.body_b = NodePath("../" + _path_of(description_joint["body_b"]))
		joint.anchor_a = _vector(description_joint, "anchor_a", 1000.0)
		joint.anchor_b = _vector(description_joint, "anchor_b", 1000.0)
		joint.axis_a = _vector(description_joint, "axis_a", 1.0)
		joint.axis_b = _vector(description_joint, "axis_b", 1.0)
		var linear: bool = joint.type == "prismatic"
		if description_joint.has("limits"):
			joint.use_limits = true
			joint.lower_limit = description_joint["limits"][0] / (1000.0 if linear else 1.0)
			joint.upper_limit = description_joint["limits"][1] / (1000.0 if linear else 1.0)
		if description_joint.has("drive"):
			joint.driven = true
			joint.drive = description_joint["drive"] / (1000.0 if linear else 1.0)
		mechanism.add_child(joint)
	return mechanism


func _path_of(body: String) -> String:
	return NESTED_UNDER + "/" + body if body == NESTED_LINK else body


# The moving base at frame k: turned about a tilted axis and carried along a line.
func _base(k: int) -> Transform:
	return Transform(Basis(Vector3(0.3, 0.2, 1).normalized(), 0.7 + 0.002 * k), Vector3(1.5, -0.3, 2.0) + Vector3(0.001, 0.0005, -0.0002) * k)


func _vector(d: Dictionary, key: String, divisor: float) -> Vector3:
	if not d.has(key):
		return Vector3.ZERO
	var v: Array = d[key]
	return Vector3(v[0], v[1], v[2]) / divisor


func _expect(condition: bool, message: String) -> bool:
	if not condition:
		failures += 1
		printerr("FAIL: " + message)
	return condition


func _finish() -> void:
	finished = true
	# GDScript's "%s" of a float keeps six decimals: the differences are printed in nanometres.
	print("delta19 in Godot: %d frames compared, largest difference from the C library %.1f nm (file), %.1f nm (nodes), %.1f nm (moving base), %d failures"
			% [frame, worst["file"] * 1e9, worst["nodes"] * 1e9, worst["moved"] * 1e9, failures])
	quit(1 if failures > 0 or frame < FRAMES else 0)
