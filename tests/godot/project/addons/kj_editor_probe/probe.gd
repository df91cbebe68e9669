tool
extends EditorPlugin
# The Kinematic Joints editor plugin in the real editor, headless: once the editor is up, its
# "Validate mechanism" button must be in the 3D editor's toolbar, and validating delta19 the way the
# button does (in the editor, where the mechanism's scripts run as tools) must report mobility 4 with
# nothing undriven. Runs only with --kj-editor-probe on the command line; quits the editor.

var failures := 0


func _enter_tree() -> void:
	if not "--kj-editor-probe" in OS.get_cmdline_args():
		return
	# The other plugins enter the tree with this one: wait for the editor's first frames.
	yield(get_tree(), "idle_frame")
	yield(get_tree(), "idle_frame")
	_probe()


func _probe() -> void:
	var button = _find_button(get_editor_interface().get_base_control(), "Validate mechanism")
	_expect(button != null, "no Validate mechanism button in the editor")
	var mechanism = load("res://addons/kinematic_joints/kinematic_mechanism.gd").new()
	mechanism.name = "delta19_in_the_editor"
	mechanism.mechanism_file = "res://delta19.json"
	add_child(mechanism)
	# The editor hands a selected mechanism to the plugin that handles it (Godot 3.2's EditorInterface
	# has no edit_node to select one from a script, so the calls it makes are made here): the button
	# shows, and pressing it validates (the report goes to the output).
	var plugin = _find_script_node(get_tree().root, "res://addons/kinematic_joints/plugin.gd")
	_expect(plugin != null, "the Kinematic Joints plugin is not in the editor")
	if plugin != null:
		_expect(plugin.handles(mechanism), "the plugin does not handle a KinematicMechanism")
		var plain := Spatial.new()
		_expect(not plugin.handles(plain), "the plugin handles a plain Spatial")
		plain.free()
		plugin.edit(mechanism)
		plugin.make_visible(true)
		_expect(button != null and button.visible, "the Validate button is not shown for a selected mechanism")
		var pressed: Dictionary = plugin.validate_selected() if button != null else {}
		_expect(pressed.get("mobility", -1) == 4, "Validate on the selected delta19: %s" % pressed)
		plugin.make_visible(false)
		_expect(button != null and not button.visible, "the Validate button stays for something else")
	var plugin_script = load("res://addons/kinematic_joints/plugin.gd")
	var report: Dictionary = plugin_script.validate_mechanism(mechanism)
	_expect(report.get("mobility", -1) == 4, "delta19's mobility in the editor: %s" % report)
	_expect(report.get("undriven_dof", -1) == 0, "delta19 undriven in the editor: %s" % report)
	print("editor plugin: Validate button %s, delta19 validated in the editor, %d failures" % ["found" if button else "missing", failures])
	get_tree().quit(1 if failures > 0 else 0)


func _find_script_node(node: Node, path: String):
	if node.get_script() != null and node.get_script().resource_path == path:
		return node
	for child in node.get_children():
		var found = _find_script_node(child, path)
		if found != null:
			return found
	return null


func _find_button(node: Node, text: String):
	if node is Button and node.text == text:
		return node
	for child in node.get_children():
		var found = _find_button(child, text)
		if found != null:
			return found
	return null


func _expect(condition: bool, message: String) -> bool:
	if not condition:
		failures += 1
		printerr("FAIL: " + message)
	return condition
