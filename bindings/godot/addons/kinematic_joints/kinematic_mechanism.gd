tool
extends Spatial
class_name KinematicMechanism, "res://addons/kinematic_joints/icons/mechanism.svg"
# A closed-chain mechanism solved exactly by the kinematic-joints library. It is built when it is
# ready: from mechanism_file (the library's JSON, MJCF or URDF) with a KinematicLink child per body,
# or else from its KinematicLink and KinematicJoint descendants. Every physics frame it sets the
# drives, solves, and writes each link's global transform. Lengths are metres, angles degrees; the
# mechanism's own transform is the library's world frame.

signal converged_changed(converged)

const LinkScript = preload("res://addons/kinematic_joints/kinematic_link.gd")
const JointScript = preload("res://addons/kinematic_joints/kinematic_joint.gd")
const NativeScriptResource = preload("res://addons/kinematic_joints/kinematic_joints_native.gdns")
const FORMATS := {"json": "json", "xml": "mjcf", "mjcf": "mjcf", "urdf": "urdf", "sdf": "sdformat"}
const DRAW_COLORS := [Color(1, 0.8, 0.2), Color(0.3, 0.8, 1), Color(1, 0.3, 0.3), Color(0.5, 1, 0.5)]

export(String, FILE, "*.json,*.xml,*.urdf,*.sdf") var mechanism_file := ""
export var solve_in_physics := true # false: call step() yourself, or let a KinematicBatch parent solve
export var drives := [] # one value per active joint (degrees or metres); empty: the joints' drives
export var joint_drives := {} # joint name -> drive value (degrees or metres): drives joints of a file by name
export var debug_draw := false setget set_debug_draw
export var debug_draw_flags := 0 # kj_mechanism_debug_draw's flags (0: everything)
export var tolerance := 0.0 # metres: the largest constraint error a solve accepts; 0: the library's 1e-13 m
# Closing the loops when built: Auto does it for URDF, MJCF and SDFormat files, whose loops are open
# as written; a JSON file or the nodes are taken as placed (the first solve closes small gaps).
export(int, "Auto", "Always", "Never") var assemble_on_build := 0

var native = null # the KinematicJointsNative holding the library's mechanism, null until built
var built := false
var converged := false
var residual := 0.0 # metres
var solve_time_ms := 0.0
var report := {}
var links := [] # the KinematicLink of each library body, by body index
var joints := [] # the KinematicJoint node of each library joint (built from nodes only)
var _link_scales := PoolVector3Array()
var _link_is_child := PoolIntArray() # 1: the link is a child of the mechanism
var _joint_indices := {} # joint name -> the library's index, for joint_drives
var _debug_geometry: ImmediateGeometry = null


func is_kinematic_mechanism() -> bool:
	return true


func _ready() -> void:
	if Engine.editor_hint:
		return
	build()


func _physics_process(_delta: float) -> void:
	if built and solve_in_physics and not Engine.editor_hint:
		step()


# Builds the library's mechanism; false, with the reason in Godot's error output, if it cannot.
func build() -> bool:
	built = false
	native = NativeScriptResource.new()
	_joint_indices = {}
	links = []
	joints = []
	var ok: bool = _load_file(mechanism_file) if mechanism_file != "" else _build_from_nodes()
	if ok and tolerance > 0.0 and not native.set_tolerance(tolerance):
		_error(native.last_error())
		ok = false
	var imported: bool = mechanism_file != "" and FORMATS.get(mechanism_file.get_extension().to_lower(), "json") != "json"
	if ok and (assemble_on_build == 1 or (assemble_on_build == 0 and imported)):
		ok = _assemble()
	if not ok:
		native = null
		return false
	_link_scales = PoolVector3Array()
	_link_is_child = PoolIntArray()
	for link in links:
		_link_scales.append(link.global_transform.basis.get_scale())
		_link_is_child.append(1 if link.get_parent() == self else 0)
	built = true
	write_links() # the assembled pose
	set_debug_draw(debug_draw)
	return true


func _assemble() -> bool:
	if not prepare_solve():
		return false
	var assembly: Dictionary = native.assemble()
	if assembly.empty():
		_error(native.last_error())
		return false
	if not assembly["closed"]:
		_error("its loops do not close: %d of %d groups stay open, %.3f mm apart" % [assembly["open_group_count"],
				assembly["group_count"], assembly["residual_m"] * 1000.0])
		return false
	return true


# One frame: the drives set, a solve, the links moved. Returns the solve's report.
func step() -> Dictionary:
	if not built:
		return {}
	if not prepare_solve():
		return {}
	return finish_solve(native.solve())


func prepare_solve() -> bool:
	var ok := true
	for joint_name in joint_drives:
		if not _joint_indices.has(joint_name):
			_joint_indices[joint_name] = native.find_joint(joint_name)
		var index: int = _joint_indices[joint_name]
		if index < 0 or not native.set_drive(index, joint_drives[joint_name]):
			_error("joint_drives: %s: %s" % [joint_name, native.last_error()])
			return false
	if drives.size() > 0:
		ok = native.set_drives(drives)
	else:
		for joint in joints:
			if joint != null and joint.driven:
				ok = native.set_drive(joint.index, joint.drive) and ok
	if not ok:
		_error(native.last_error())
	return ok


func finish_solve(solved: Dictionary) -> Dictionary:
	if solved.empty():
		_error(native.last_error())
		return solved
	report = solved
	residual = solved["residual_m"]
	solve_time_ms = solved["solve_time_ms"]
	write_links()
	if solved["converged"] != converged:
		converged = solved["converged"]
		emit_signal("converged_changed", converged)
	if _debug_geometry != null:
		_draw()
	return solved


# Every link's transform from the library's poses, in one native call: a child of the mechanism gets
# the pose as its local transform (no product with the base and its inverse), a link deeper down its
# global transform, the mechanism's times the pose; a scaled link keeps its scale along its own axes.
func write_links() -> void:
	if not native.write_links(links, _link_scales, _link_is_child, global_transform):
		_error(native.last_error())


# The library's validation: {mobility, undriven_dof, error_count, warning_count, messages}; the
# messages also go to Godot's output (errors as errors).
func validate() -> Dictionary:
	if not built:
		_error("not built")
		return {}
	var result: Dictionary = native.validate()
	for message in result.get("messages", []):
		if result["error_count"] > 0:
			push_error("%s: %s" % [name, message])
		else:
			print("%s: %s" % [name, message])
	return result


# The drive values (one per active joint) that bring local_point of link to world_target (global
# coordinates); the mechanism does not move. {values, reachable}.
func solve_inverse(link: Spatial, local_point: Vector3, world_target: Vector3) -> Dictionary:
	var body := _body_of(link)
	if body < 0:
		return {}
	var result: Dictionary = native.solve_inverse(body, local_point, global_transform.affine_inverse() * world_target)
	if result.empty():
		_error(native.last_error())
	elif not result["reachable"]:
		_out_of_reach(link, world_target)
	return result


# The same, and the mechanism moved there; returns whether the target was reached.
func drive_to_position(link: Spatial, local_point: Vector3, world_target: Vector3) -> bool:
	var body := _body_of(link)
	if body < 0:
		return false
	var reachable: bool = native.drive_to_position(body, local_point, global_transform.affine_inverse() * world_target)
	if native.last_error() != "":
		_error(native.last_error())
		return false
	drives = []
	write_links()
	if not reachable:
		_out_of_reach(link, world_target)
	return reachable


# Every solve from now on moves the drives so that local_point of link follows world_target.
func set_target(link: Spatial, local_point: Vector3, world_target: Vector3) -> bool:
	var body := _body_of(link)
	if body < 0:
		return false
	drives = []
	if not native.set_target(body, local_point, global_transform.affine_inverse() * world_target):
		_error(native.last_error())
		return false
	return true


func clear_target(link: Spatial) -> bool:
	var body := _body_of(link)
	return body >= 0 and native.clear_target(body)


func set_debug_draw(on: bool) -> void:
	debug_draw = on
	if not is_inside_tree() or Engine.editor_hint:
		return
	if on and _debug_geometry == null:
		_debug_geometry = ImmediateGeometry.new()
		_debug_geometry.name = "KinematicDebugDraw"
		var material := SpatialMaterial.new()
		material.flags_unshaded = true
		material.vertex_color_use_as_albedo = true
		_debug_geometry.material_override = material
		add_child(_debug_geometry)
		if built:
			_draw()
	elif not on and _debug_geometry != null:
		_debug_geometry.queue_free()
		_debug_geometry = null


func _draw() -> void:
	var drawing: Dictionary = native.debug_draw(debug_draw_flags, 0.0)
	_debug_geometry.clear()
	if drawing.empty():
		_error(native.last_error())
		return
	var lines: PoolVector3Array = drawing["lines"]
	var kinds: PoolIntArray = drawing["kinds"]
	_debug_geometry.begin(Mesh.PRIMITIVE_LINES)
	for i in range(kinds.size()):
		_debug_geometry.set_color(DRAW_COLORS[kinds[i] % DRAW_COLORS.size()])
		_debug_geometry.add_vertex(lines[2 * i])
		_debug_geometry.add_vertex(lines[2 * i + 1])
	_debug_geometry.end()


func _body_of(link: Spatial) -> int:
	var body: int = links.find(link) if built else -1
	if body < 0:
		_error("%s is not a link of this mechanism" % [link.name if link != null else "null"])
	return body


func _out_of_reach(link: Spatial, world_target: Vector3) -> void:
	push_warning("KinematicMechanism %s: the target %s of link %s is out of reach (the nearest pose is used)" % [_label(), world_target, link.name])


func _label() -> String:
	return str(get_path()) if is_inside_tree() else name


func _error(message: String) -> void:
	push_error("KinematicMechanism %s: %s" % [_label(), message])


# ---- Building from a file -------------------------------------------------------------------

func _load_file(path: String) -> bool:
	var format: String = FORMATS.get(path.get_extension().to_lower(), "")
	if format == "":
		_error("%s: not a mechanism file (.json, .xml for MJCF, .urdf or .sdf)" % path)
		return false
	var file := File.new()
	if file.open(path, File.READ) != OK:
		_error("%s: cannot be read" % path)
		return false
	var text := file.get_as_text()
	file.close()
	if not native.load_text(text, format):
		_error("%s: %s" % [path, native.last_error()])
		return false
	for body in range(native.body_count()):
		var body_name: String = native.body_name(body)
		var node_name := body_name if body_name != "" else "body_%d" % body
		var link = get_node_or_null(node_name)
		if link == null:
			link = LinkScript.new()
			link.name = node_name
			add_child(link)
		elif not link is Spatial:
			_error("%s: the child %s of body %s is not a Spatial" % [path, node_name, body_name])
			return false
		if "fixed" in link:
			link.fixed = native.body_is_fixed(body)
		link.transform = Transform.IDENTITY
		links.append(link)
	# The poses are written once the scales are known (build); until then the links stand at the assembled pose.
	var world := global_transform
	for body in range(links.size()):
		links[body].global_transform = world * native.body_transform(body)
	return true


# ---- Building from nodes ----------------------------------------------------------------------

func _build_from_nodes() -> bool:
	var found_links := []
	var found_joints := []
	_collect(self, found_links, found_joints)
	if found_joints.empty():
		_error("no KinematicJoint below it and no mechanism_file")
		return false
	var world_inverse := global_transform.affine_inverse()
	for link in found_links:
		var body: int = native.add_body(str(link.name), world_inverse * link.global_transform, link.fixed)
		if body < 0:
			_error("link %s: %s" % [link.get_path(), native.last_error()])
			return false
		links.append(link)
	for joint in found_joints:
		if not _add_joint(joint):
			return false
	return true


func _collect(node: Node, found_links: Array, found_joints: Array) -> void:
	for child in node.get_children():
		if child.get_script() == LinkScript:
			found_links.append(child)
		elif child.get_script() == JointScript:
			found_joints.append(child)
		if child.has_method("is_kinematic_mechanism"):
			continue # a nested mechanism solves on its own
		_collect(child, found_links, found_joints)


func _add_joint(joint: Node) -> bool:
	var bodies := []
	for side in ["body_a", "body_b"]:
		var path = joint.get(side)
		if path == null or path == NodePath(""):
			_error("joint %s: %s is not set (a KinematicLink, or the mechanism for the world)" % [joint.get_path(), side])
			return false
		var node = joint.get_node_or_null(path)
		if node == null:
			_error("joint %s: %s names %s, which does not exist" % [joint.get_path(), side, path])
			return false
		if node == self:
			bodies.append(-1)
		elif links.has(node):
			bodies.append(links.find(node))
		else:
			_error("joint %s: %s names %s, which is not a KinematicLink of this mechanism" % [joint.get_path(), side, node.get_path()])
			return false
	var index: int = native.add_joint(str(joint.name), joint.type, bodies[0], bodies[1], joint.anchor_a, joint.anchor_b,
			joint.axis_a, joint.axis_b, joint.lead, joint.distance, joint.value_at_assembly)
	if index < 0:
		_error("joint %s: %s" % [joint.get_path(), native.last_error()])
		return false
	joint.index = index
	if joint.use_limits and not native.set_limits(index, true, joint.lower_limit, joint.upper_limit):
		_error("joint %s: %s" % [joint.get_path(), native.last_error()])
		return false
	if joint.driven and not native.set_drive(index, joint.drive):
		_error("joint %s: %s" % [joint.get_path(), native.last_error()])
		return false
	while joints.size() < index:
		joints.append(null)
	joints.append(joint)
	return true
