extends SceneTree
# The motion calls through the addon, on delta19 loaded from its file and standing on a turned and
# shifted base (so every point is converted between Godot's global frame and the library's):
# solve_inverse finds the drives of a pose reached by known drives, drive_to_position and set_target
# bring the tool point there, and converged_changed fires once when the first solve converges.

const Mechanism = preload("res://addons/kinematic_joints/kinematic_mechanism.gd")

const KNOWN_DRIVES := [12.0, -7.0, 4.0, 30.0]
# The target passes through a Vector3 (32-bit): 1.2e-7 m at 2 m from the origin, 3e-7 with the
# base's float transform; a reached point within 1e-6 m. Over delta19's 0.35 m arms a point 1e-6 m
# off is up to 3e-6 rad, 2e-4 degrees, of a motor (measured: 1.6e-5 degrees).
const POINT_TOLERANCE := 1e-6
const DEGREE_TOLERANCE := 2e-4

var failures := 0
var signals := []


func _initialize() -> void:
	var delta = Mechanism.new()
	delta.name = "delta19_targets"
	delta.mechanism_file = "res://delta19.json"
	delta.solve_in_physics = false
	delta.transform = Transform(Basis(Vector3(1, 0.5, 0.2).normalized(), 0.9), Vector3(-1.2, 0.4, 1.6))
	root.add_child(delta)
	delta.connect("converged_changed", self, "_on_converged_changed")
	var tcp: Spatial = delta.get_node("tcp")

	delta.drives = KNOWN_DRIVES
	delta.step()
	_expect(signals == [true], "converged_changed after the first solve: %s" % [signals])
	var known_point: Vector3 = tcp.global_transform.origin
	delta.drives = [0.0, 0.0, 0.0, 0.0]
	delta.step()
	_expect(tcp.global_transform.origin.distance_to(known_point) > 0.01, "the drives at 0 leave the tool where it was")

	var inverse: Dictionary = delta.solve_inverse(tcp, Vector3.ZERO, known_point)
	_expect(inverse.get("reachable", false), "solve_inverse: a pose the drives reached is unreachable")
	var values: Array = inverse.get("values", [])
	for i in range(3):
		_expect(values.size() == 4 and abs(values[i] - KNOWN_DRIVES[i]) < DEGREE_TOLERANCE,
				"solve_inverse: motor %d gives %s, reached by %s" % [i, values, KNOWN_DRIVES])
	_expect(tcp.global_transform.origin.distance_to(known_point) > 0.01, "solve_inverse moved the mechanism")

	_expect(delta.drive_to_position(tcp, Vector3.ZERO, known_point), "drive_to_position: unreachable")
	_expect(tcp.global_transform.origin.distance_to(known_point) < POINT_TOLERANCE,
			"drive_to_position left the tool %s m from the point" % tcp.global_transform.origin.distance_to(known_point))

	var target: Vector3 = known_point + delta.global_transform.basis * Vector3(0.05, -0.03, 0.04)
	_expect(delta.set_target(tcp, Vector3.ZERO, target), "set_target failed")
	var tracked: Dictionary = delta.step()
	_expect(tracked.get("reachable", false), "the target 7 cm away is unreachable: %s" % tracked)
	_expect(tcp.global_transform.origin.distance_to(target) < POINT_TOLERANCE,
			"set_target left the tool %s m from the target" % tcp.global_transform.origin.distance_to(target))
	_expect(delta.clear_target(tcp), "clear_target failed")
	_expect(signals == [true], "converged_changed fired again: %s" % [signals])
	_check_debug_draw(delta)
	print("targets in Godot: %d failures" % failures)
	quit(1 if failures > 0 else 0)


# Debug drawing: an ImmediateGeometry child while it is on, none after; the library's lines in the
# mechanism's frame, each connector (KJ_DRAW_CONNECTOR, 4) from a link's origin, and no gap
# (KJ_DRAW_GAP, 5) in a closed mechanism.
func _check_debug_draw(delta) -> void:
	delta.debug_draw = true
	delta.step()
	var geometry = delta.get_node_or_null("KinematicDebugDraw")
	_expect(geometry is ImmediateGeometry, "debug_draw on made no ImmediateGeometry")
	var drawing: Dictionary = delta.native.debug_draw(0, 0.0)
	var lines: PoolVector3Array = drawing.get("lines", PoolVector3Array())
	var kinds: PoolIntArray = drawing.get("kinds", PoolIntArray())
	_expect(kinds.size() > 0 and lines.size() == 2 * kinds.size(), "debug_draw: %d lines for %d kinds" % [lines.size(), kinds.size()])
	var connectors := 0
	for i in range(kinds.size()):
		_expect(kinds[i] != 5, "a gap drawn in a closed mechanism")
		if kinds[i] != 4:
			continue
		connectors += 1
		var from_origin := false
		for link in delta.links:
			if lines[2 * i].distance_to(link.transform.origin) < 1e-6 or lines[2 * i + 1].distance_to(link.transform.origin) < 1e-6:
				from_origin = true
		_expect(from_origin, "connector %d starts at no link's origin" % i)
	_expect(connectors >= 2 * 19, "%d connectors for 19 joints" % connectors)
	delta.debug_draw = false
	_expect(geometry.is_queued_for_deletion(), "debug_draw off kept the ImmediateGeometry")


func _on_converged_changed(converged: bool) -> void:
	signals.append(converged)


func _expect(condition: bool, message: String) -> bool:
	if not condition:
		failures += 1
		printerr("FAIL: " + message)
	return condition
