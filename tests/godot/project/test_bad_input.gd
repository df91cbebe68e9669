extends SceneTree
# Bad input through Godot: each case must fail to build (or report unreachable) with an error in
# Godot's output naming the node or file (run_tests.sh checks test_bad_input.expected against the
# output), the engine must not crash, and a good mechanism in the same scene keeps running.

const Mechanism = preload("res://addons/kinematic_joints/kinematic_mechanism.gd")
const Link = preload("res://addons/kinematic_joints/kinematic_link.gd")
const Joint = preload("res://addons/kinematic_joints/kinematic_joint.gd")

const RUN_FRAMES := 120

var failures := 0
var good
var frame := 0
var finished := false


func _initialize() -> void:
	_expect_not_built(_pendulum("joint_to_plain_node", true, false), "a joint naming a plain Spatial")
	_expect_not_built(_pendulum("joint_without_body_b", false, true), "a joint without body_b")
	var missing = Mechanism.new()
	missing.name = "missing_file"
	missing.mechanism_file = "res://no_such_mechanism.json"
	_expect_not_built(missing, "a missing file")
	var file := File.new()
	file.open("user://malformed.json", File.WRITE)
	file.store_string('{"format": "kinematic-joints", "version": 1, "bodies": [ {"name": "base", "fixed": tru')
	file.close()
	var malformed = Mechanism.new()
	malformed.name = "malformed_file"
	malformed.mechanism_file = "user://malformed.json"
	_expect_not_built(malformed, "a malformed file")
	var wrong_kind = Mechanism.new()
	wrong_kind.name = "wrong_kind"
	wrong_kind.mechanism_file = "res://project.godot"
	_expect_not_built(wrong_kind, "a file that is no mechanism format")

	good = Mechanism.new()
	good.name = "delta19_keeps_running"
	good.mechanism_file = "res://delta19.json"
	root.add_child(good)
	_expect(good.built, "delta19 did not build")
	if good.built:
		var tcp: Spatial = good.get_node("tcp")
		var reachable: bool = good.drive_to_position(tcp, Vector3.ZERO, Vector3(0, 0, -5))
		_expect(not reachable, "a target 5 m below a 1 m Delta was reported reachable")
		var inverse: Dictionary = good.solve_inverse(tcp, Vector3.ZERO, Vector3(3, 0, 0))
		_expect(not inverse.get("reachable", true), "solve_inverse called a target 3 m away reachable")
		_expect(good.native.set_drives([1.0]) == false, "set_drives took one value for four drives")
		_expect(good.native.add_joint("x", "hinge", 0, 1, Vector3(), Vector3(), Vector3(0, 0, 1), Vector3(), 0.0, 0.0, 0.0) == -1, "an unknown joint type was added")
		_expect(good.native.last_error().find("hinge") >= 0, "the unknown type's error does not name it: " + good.native.last_error())
		_expect(good.native.body_transform(99) == Transform.IDENTITY, "a body index out of range gave a pose")
		_expect(good.native.last_error() != "", "a body index out of range left no error")
		_expect(good.native.solve_inverse("tcp", 1, Vector3.ZERO).empty(), "solve_inverse took a String for a body")
		_expect(good.native.last_error().find("solve_inverse expects (body: int") >= 0, "wrong argument types: " + good.native.last_error())
		_expect(good.native.set_drive(0, NAN) == false, "a NaN drive was taken")
		# write_links refuses, writing nothing, links that are freed, not Spatials, or too few.
		var links: Array = good.links.duplicate()
		var scales := PoolVector3Array()
		var local := PoolIntArray()
		for _i in range(links.size()):
			scales.append(Vector3.ONE)
			local.append(1)
		var freed := Spatial.new()
		freed.free()
		var tcp_before: Transform = links[4].transform
		links[3] = freed
		_expect(not good.native.write_links(links, scales, local, Transform.IDENTITY), "write_links took a freed node")
		_expect(good.native.last_error().find("freed or not a Spatial") >= 0, "write_links' error: " + good.native.last_error())
		links[3] = Node.new()
		_expect(not good.native.write_links(links, scales, local, Transform.IDENTITY), "write_links took a plain Node")
		links[3].free()
		links.pop_back()
		_expect(not good.native.write_links(links, scales, local, Transform.IDENTITY), "write_links took too few links")
		_expect(good.links[4].transform == tcp_before, "a refused write_links moved a link")
		good.drives = [10.0, -5.0, 3.0, 45.0]
	var empty = load("res://addons/kinematic_joints/kinematic_joints_native.gdns").new()
	_expect(empty.solve().empty() and empty.last_error().find("no mechanism yet") >= 0, "solve with no mechanism: " + empty.last_error())
	_expect(empty.active_joints().empty() and empty.validate().empty(), "a mechanism-less native answered")
	_expect(empty.load_text("{", "json") == false and empty.last_error() != "", "half a JSON object loaded")
	_expect(empty.load_text("<robot/>", "collada") == false and empty.last_error().find("collada") >= 0, "an unknown format: " + empty.last_error())


func _iteration(_delta: float) -> bool:
	if finished:
		return true
	frame += 1
	if frame > RUN_FRAMES:
		_expect(good.converged, "delta19 did not converge after the bad input")
		finished = true
		print("bad input in Godot: %d frames run after it, %d failures" % [RUN_FRAMES, failures])
		quit(1 if failures > 0 else 0)
	return finished


# A pendulum of one link whose joint names something that is not a KinematicLink, or nothing.
func _pendulum(name: String, plain_body: bool, no_body_b: bool):
	var mechanism = Mechanism.new()
	mechanism.name = name
	var body: Spatial = Spatial.new() if plain_body else Link.new()
	body.name = "arm"
	mechanism.add_child(body)
	var joint = Joint.new()
	joint.name = "hinge"
	joint.body_a = NodePath("..")
	joint.body_b = NodePath("" if no_body_b else "../arm")
	mechanism.add_child(joint)
	return mechanism


func _expect_not_built(mechanism, what: String) -> void:
	root.add_child(mechanism)
	_expect(not mechanism.built, "%s built" % what)


func _expect(condition: bool, message: String) -> bool:
	if not condition:
		failures += 1
		printerr("FAIL: " + message)
	return condition
