<abi-corpus version='2.1' architecture='elf-amd-x86_64' soname='libkinematic_joints.so.0'>
  <elf-needed>
    <dependency name='libasan.so.8'/>
    <dependency name='libtinyxml2.so.9'/>
    <dependency name='libspqr.so.2'/>
    <dependency name='libcholmod.so.3'/>
    <dependency name='libsuitesparseconfig.so.5'/>
    <dependency name='libstdc++.so.6'/>
    <dependency name='libm.so.6'/>
    <dependency name='libubsan.so.1'/>
    <dependency name='libgcc_s.so.1'/>
    <dependency name='libc.so.6'/>
  </elf-needed>
  <elf-function-symbols>
    <elf-symbol name='kj_body_def_init' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_body_get_name' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_body_get_pose' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_body_set_fixed' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_body_set_pose' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_check_abi' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_clear_drive' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_def_init' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_get_coordinates' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_get_name' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_get_state' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_get_value' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_set_drive' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_joint_set_limits' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_last_error_message' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_active_joint_count' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_add_body' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_add_joint' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_assemble' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_body_count' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_clear_target' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_create' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_destroy' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_drive_to_position' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_find_body' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_find_joint' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_get_active_joints' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_get_body_poses' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_get_joint_values' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_get_message' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_get_solve_report' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_get_solver_settings' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_import_mjcf' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_import_sdformat' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_import_urdf' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_joint_count' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_load_json' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_save_json' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_set_drive_values' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_set_solver_settings' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_set_target' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_set_target_pose' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_solve' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_solve_inverse' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_mechanism_validate' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_shutdown' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_solve_batch' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_solver_settings_init' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_status_string' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_version_number' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='kj_version_string' version='KJ_0' is-default-version='yes' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
  </elf-function-symbols>
  <abi-instr address-size='64' path='/work/main/capi/api_batch.cpp' language='LANG_C_plus_plus_14'>
    <qualified-type-def type-id='type-id-1' const='yes' id='type-id-2'/>
    <pointer-type-def type-id='type-id-2' size-in-bits='64' id='type-id-3'/>
    <function-decl name='kj_solve_batch' mangled-name='kj_solve_batch' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_solve_batch@@KJ_0'>
      <parameter type-id='type-id-3' name='mechanisms'/>
      <parameter type-id='type-id-4' name='count'/>
      <parameter type-id='type-id-4' name='threads'/>
      <parameter type-id='type-id-5' name='out'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_shutdown' mangled-name='kj_shutdown' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_shutdown@@KJ_0'>
      <return type-id='type-id-6'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/capi/api_build.cpp' language='LANG_C_plus_plus_14'>
    <type-decl name='double' size-in-bits='64' id='type-id-7'/>
    <class-decl name='kj_body_def' size-in-bits='640' is-struct='yes' visibility='default' id='type-id-8'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='internal_cookie' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='name' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='pose' type-id='type-id-11' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='fixed' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='608'>
        <var-decl name='_reserved' type-id='type-id-4' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_joint_def' size-in-bits='1216' is-struct='yes' visibility='default' id='type-id-12'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='internal_cookie' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='name' type-id='type-id-10' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='type' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='body_a' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='body_b' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='224'>
        <var-decl name='use_limits' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='anchor_a' type-id='type-id-13' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='anchor_b' type-id='type-id-13' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='axis_a' type-id='type-id-13' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='axis_b' type-id='type-id-13' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1024'>
        <var-decl name='lower_limit' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1088'>
        <var-decl name='upper_limit' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1152'>
        <var-decl name='value_at_assembly' type-id='type-id-7' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_pose' size-in-bits='448' is-struct='yes' visibility='default' id='type-id-14'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='position' type-id='type-id-13' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='rotation' type-id='type-id-15' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_quat' size-in-bits='256' is-struct='yes' visibility='default' id='type-id-16'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='x' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='y' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='z' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='w' type-id='type-id-7' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_solver_settings' size-in-bits='512' is-struct='yes' visibility='default' id='type-id-17'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='internal_cookie' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='max_iterations' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='max_substeps' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='damping' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='tolerance_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='length_scale_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='max_drive_step_deg' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='max_drive_step_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='use_dense_backend' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='480'>
        <var-decl name='_reserved' type-id='type-id-4' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_vec3' size-in-bits='192' is-struct='yes' visibility='default' id='type-id-18'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='x' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='y' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='z' type-id='type-id-7' visibility='default'/>
      </data-member>
    </class-decl>
    <typedef-decl name='__uint32_t' type-id='type-id-19' id='type-id-20'/>
    <typedef-decl name='kj_body_def' type-id='type-id-8' id='type-id-21'/>
    <typedef-decl name='kj_joint_def' type-id='type-id-12' id='type-id-22'/>
    <typedef-decl name='kj_pose' type-id='type-id-14' id='type-id-11'/>
    <typedef-decl name='kj_quat' type-id='type-id-16' id='type-id-15'/>
    <typedef-decl name='kj_solver_settings' type-id='type-id-17' id='type-id-23'/>
    <typedef-decl name='kj_vec3' type-id='type-id-18' id='type-id-13'/>
    <typedef-decl name='uint32_t' type-id='type-id-20' id='type-id-9'/>
    <type-decl name='unsigned int' size-in-bits='32' id='type-id-19'/>
    <qualified-type-def type-id='type-id-7' const='yes' id='type-id-24'/>
    <pointer-type-def type-id='type-id-24' size-in-bits='64' id='type-id-25'/>
    <qualified-type-def type-id='type-id-4' const='yes' id='type-id-26'/>
    <pointer-type-def type-id='type-id-26' size-in-bits='64' id='type-id-27'/>
    <qualified-type-def type-id='type-id-21' const='yes' id='type-id-28'/>
    <pointer-type-def type-id='type-id-28' size-in-bits='64' id='type-id-29'/>
    <qualified-type-def type-id='type-id-22' const='yes' id='type-id-30'/>
    <pointer-type-def type-id='type-id-30' size-in-bits='64' id='type-id-31'/>
    <qualified-type-def type-id='type-id-23' const='yes' id='type-id-32'/>
    <pointer-type-def type-id='type-id-32' size-in-bits='64' id='type-id-33'/>
    <pointer-type-def type-id='type-id-4' size-in-bits='64' id='type-id-34'/>
    <pointer-type-def type-id='type-id-21' size-in-bits='64' id='type-id-35'/>
    <pointer-type-def type-id='type-id-22' size-in-bits='64' id='type-id-36'/>
    <pointer-type-def type-id='type-id-23' size-in-bits='64' id='type-id-37'/>
    <function-decl name='kj_body_def_init' mangled-name='kj_body_def_init' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_body_def_init@@KJ_0'>
      <parameter type-id='type-id-35' name='def'/>
      <parameter type-id='type-id-9' name='struct_size'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_add_body' mangled-name='kj_mechanism_add_body' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_add_body@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-29' name='def'/>
      <parameter type-id='type-id-34' name='out_body'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_find_body' mangled-name='kj_mechanism_find_body' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_find_body@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-10' name='name'/>
      <parameter type-id='type-id-34' name='out_body'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_def_init' mangled-name='kj_joint_def_init' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_def_init@@KJ_0'>
      <parameter type-id='type-id-36' name='def'/>
      <parameter type-id='type-id-9' name='struct_size'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_add_joint' mangled-name='kj_mechanism_add_joint' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_add_joint@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-31' name='def'/>
      <parameter type-id='type-id-34' name='out_joint'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_find_joint' mangled-name='kj_mechanism_find_joint' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_find_joint@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-10' name='name'/>
      <parameter type-id='type-id-34' name='out_joint'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_set_drive' mangled-name='kj_joint_set_drive' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_set_drive@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='joint'/>
      <parameter type-id='type-id-7' name='value'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_clear_drive' mangled-name='kj_joint_clear_drive' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_clear_drive@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='joint'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_set_drive_values' mangled-name='kj_mechanism_set_drive_values' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_set_drive_values@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-27' name='joints'/>
      <parameter type-id='type-id-25' name='values'/>
      <parameter type-id='type-id-4' name='count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_set_limits' mangled-name='kj_joint_set_limits' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_set_limits@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='joint'/>
      <parameter type-id='type-id-4' name='use_limits'/>
      <parameter type-id='type-id-7' name='lower'/>
      <parameter type-id='type-id-7' name='upper'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_solver_settings_init' mangled-name='kj_solver_settings_init' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_solver_settings_init@@KJ_0'>
      <parameter type-id='type-id-37' name='settings'/>
      <parameter type-id='type-id-9' name='struct_size'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_set_solver_settings' mangled-name='kj_mechanism_set_solver_settings' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_set_solver_settings@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-33' name='settings'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_get_solver_settings' mangled-name='kj_mechanism_get_solver_settings' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_get_solver_settings@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-37' name='out_settings'/>
      <return type-id='type-id-6'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/capi/api_files.cpp' language='LANG_C_plus_plus_14'>
    <function-decl name='kj_mechanism_load_json' mangled-name='kj_mechanism_load_json' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_load_json@@KJ_0'>
      <parameter type-id='type-id-10' name='text'/>
      <parameter type-id='type-id-38' name='length'/>
      <parameter type-id='type-id-39' name='out_mechanism'/>
      <parameter type-id='type-id-40' name='error_buffer'/>
      <parameter type-id='type-id-38' name='capacity'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_import_mjcf' mangled-name='kj_mechanism_import_mjcf' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_import_mjcf@@KJ_0'>
      <parameter type-id='type-id-10' name='text'/>
      <parameter type-id='type-id-38' name='length'/>
      <parameter type-id='type-id-10' name='keyframe'/>
      <parameter type-id='type-id-39' name='out_mechanism'/>
      <parameter type-id='type-id-40' name='message_buffer'/>
      <parameter type-id='type-id-38' name='capacity'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_import_urdf' mangled-name='kj_mechanism_import_urdf' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_import_urdf@@KJ_0'>
      <parameter type-id='type-id-10' name='text'/>
      <parameter type-id='type-id-38' name='length'/>
      <parameter type-id='type-id-39' name='out_mechanism'/>
      <parameter type-id='type-id-40' name='message_buffer'/>
      <parameter type-id='type-id-38' name='capacity'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_import_sdformat' mangled-name='kj_mechanism_import_sdformat' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_import_sdformat@@KJ_0'>
      <parameter type-id='type-id-10' name='text'/>
      <parameter type-id='type-id-38' name='length'/>
      <parameter type-id='type-id-39' name='out_mechanism'/>
      <parameter type-id='type-id-40' name='message_buffer'/>
      <parameter type-id='type-id-38' name='capacity'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_save_json' mangled-name='kj_mechanism_save_json' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_save_json@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-40' name='buffer'/>
      <parameter type-id='type-id-38' name='capacity'/>
      <parameter type-id='type-id-41' name='out_needed'/>
      <return type-id='type-id-6'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/capi/api_inverse.cpp' language='LANG_C_plus_plus_14'>
    <function-decl name='kj_mechanism_active_joint_count' mangled-name='kj_mechanism_active_joint_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_active_joint_count@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-34' name='out_count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_get_active_joints' mangled-name='kj_mechanism_get_active_joints' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_get_active_joints@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-34' name='joints'/>
      <parameter type-id='type-id-4' name='capacity'/>
      <parameter type-id='type-id-34' name='out_count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_solve_inverse' mangled-name='kj_mechanism_solve_inverse' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_solve_inverse@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='link'/>
      <parameter type-id='type-id-13' name='local_point'/>
      <parameter type-id='type-id-13' name='world_target'/>
      <parameter type-id='type-id-42' name='out_values'/>
      <parameter type-id='type-id-4' name='capacity'/>
      <parameter type-id='type-id-34' name='out_reachable'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_drive_to_position' mangled-name='kj_mechanism_drive_to_position' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_drive_to_position@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='link'/>
      <parameter type-id='type-id-13' name='local_point'/>
      <parameter type-id='type-id-13' name='world_target'/>
      <parameter type-id='type-id-34' name='out_reachable'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_set_target' mangled-name='kj_mechanism_set_target' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_set_target@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='link'/>
      <parameter type-id='type-id-13' name='local_point'/>
      <parameter type-id='type-id-13' name='world_target'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_set_target_pose' mangled-name='kj_mechanism_set_target_pose' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_set_target_pose@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='link'/>
      <parameter type-id='type-id-13' name='local_point'/>
      <parameter type-id='type-id-43' name='world_pose'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_clear_target' mangled-name='kj_mechanism_clear_target' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_clear_target@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='link'/>
      <return type-id='type-id-6'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/capi/api_library.cpp' language='LANG_C_plus_plus_14'>
    <type-decl name='int' size-in-bits='32' id='type-id-44'/>
    <typedef-decl name='__int32_t' type-id='type-id-44' id='type-id-45'/>
    <typedef-decl name='__uint64_t' type-id='type-id-46' id='type-id-47'/>
    <typedef-decl name='int32_t' type-id='type-id-45' id='type-id-4'/>
    <typedef-decl name='kj_mechanism_id' type-id='type-id-48' id='type-id-1'/>
    <typedef-decl name='kj_status' type-id='type-id-4' id='type-id-6'/>
    <typedef-decl name='uint64_t' type-id='type-id-47' id='type-id-48'/>
    <type-decl name='unsigned long int' size-in-bits='64' id='type-id-46'/>
    <pointer-type-def type-id='type-id-1' size-in-bits='64' id='type-id-39'/>
    <function-decl name='kj_version_number' mangled-name='kj_version_number' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_version_number@@KJ_0'>
      <return type-id='type-id-4'/>
    </function-decl>
    <function-decl name='kj_version_string' mangled-name='kj_version_string' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_version_string@@KJ_0'>
      <return type-id='type-id-10'/>
    </function-decl>
    <function-decl name='kj_check_abi' mangled-name='kj_check_abi' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_check_abi@@KJ_0'>
      <parameter type-id='type-id-4' name='header_abi_version'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_status_string' mangled-name='kj_status_string' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_status_string@@KJ_0'>
      <parameter type-id='type-id-6' name='status'/>
      <return type-id='type-id-10'/>
    </function-decl>
    <function-decl name='kj_mechanism_create' mangled-name='kj_mechanism_create' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_create@@KJ_0'>
      <parameter type-id='type-id-39' name='out_mechanism'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_destroy' mangled-name='kj_mechanism_destroy' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_destroy@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <return type-id='type-id-6'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/capi/api_state.cpp' language='LANG_C_plus_plus_14'>
    <array-type-def dimensions='1' type-id='type-id-49' size-in-bits='2048' id='type-id-50'>
      <subrange length='256' type-id='type-id-46' id='type-id-51'/>
    </array-type-def>
    <array-type-def dimensions='1' type-id='type-id-7' size-in-bits='192' id='type-id-52'>
      <subrange length='3' type-id='type-id-46' id='type-id-53'/>
    </array-type-def>
    <class-decl name='kj_assembly_report' size-in-bits='320' is-struct='yes' visibility='default' id='type-id-54'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='closed' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='group_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='open_group_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='starts' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='iterations' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='unsearched_group_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='224'>
        <var-decl name='_reserved' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='residual_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_joint_state' size-in-bits='576' is-struct='yes' visibility='default' id='type-id-55'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='type' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='driven' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='drive_clamped' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='limit_active' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='coordinate_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='value' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='drive_request' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='drive_target' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='coordinates' type-id='type-id-52' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_message' size-in-bits='2240' is-struct='yes' visibility='default' id='type-id-56'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='code' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='severity' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='body' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='joint' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='_reserved' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='text' type-id='type-id-50' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_solve_report' size-in-bits='768' is-struct='yes' visibility='default' id='type-id-57'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='converged' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='termination' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='iterations' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='factorizations' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='substeps' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='active_limit_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='224'>
        <var-decl name='clamped_drive_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='worst_joint' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='288'>
        <var-decl name='_reserved' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='residual_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='structural_residual_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='drive_residual_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='solve_time_ms' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='singularity_measure' type-id='type-id-7' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='reachable' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='672'>
        <var-decl name='target_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='704'>
        <var-decl name='target_distance_mm' type-id='type-id-7' visibility='default'/>
      </data-member>
    </class-decl>
    <class-decl name='kj_validation_report' size-in-bits='448' is-struct='yes' visibility='default' id='type-id-58'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-9' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='body_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='moving_body_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='joint_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='drive_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='loop_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='grubler_dof' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='224'>
        <var-decl name='mobility' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='redundant_constraints' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='288'>
        <var-decl name='undriven_dof' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='message_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='352'>
        <var-decl name='error_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='warning_count' type-id='type-id-4' visibility='default'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='416'>
        <var-decl name='_reserved' type-id='type-id-4' visibility='default'/>
      </data-member>
    </class-decl>
    <typedef-decl name='kj_assembly_report' type-id='type-id-54' id='type-id-59'/>
    <typedef-decl name='kj_joint_state' type-id='type-id-55' id='type-id-60'/>
    <typedef-decl name='kj_message' type-id='type-id-56' id='type-id-61'/>
    <typedef-decl name='kj_solve_report' type-id='type-id-57' id='type-id-62'/>
    <typedef-decl name='kj_validation_report' type-id='type-id-58' id='type-id-63'/>
    <typedef-decl name='size_t' type-id='type-id-46' id='type-id-38'/>
    <pointer-type-def type-id='type-id-49' size-in-bits='64' id='type-id-40'/>
    <qualified-type-def type-id='type-id-11' const='yes' id='type-id-64'/>
    <pointer-type-def type-id='type-id-64' size-in-bits='64' id='type-id-43'/>
    <pointer-type-def type-id='type-id-7' size-in-bits='64' id='type-id-42'/>
    <pointer-type-def type-id='type-id-59' size-in-bits='64' id='type-id-65'/>
    <pointer-type-def type-id='type-id-60' size-in-bits='64' id='type-id-66'/>
    <pointer-type-def type-id='type-id-61' size-in-bits='64' id='type-id-67'/>
    <pointer-type-def type-id='type-id-11' size-in-bits='64' id='type-id-68'/>
    <pointer-type-def type-id='type-id-62' size-in-bits='64' id='type-id-5'/>
    <pointer-type-def type-id='type-id-63' size-in-bits='64' id='type-id-69'/>
    <pointer-type-def type-id='type-id-38' size-in-bits='64' id='type-id-41'/>
    <function-decl name='kj_body_get_name' mangled-name='kj_body_get_name' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_body_get_name@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='body'/>
      <parameter type-id='type-id-40' name='buffer'/>
      <parameter type-id='type-id-38' name='capacity'/>
      <parameter type-id='type-id-41' name='out_needed'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_get_name' mangled-name='kj_joint_get_name' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_get_name@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='joint'/>
      <parameter type-id='type-id-40' name='buffer'/>
      <parameter type-id='type-id-38' name='capacity'/>
      <parameter type-id='type-id-41' name='out_needed'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_solve' mangled-name='kj_mechanism_solve' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_solve@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-5' name='out_report'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_assemble' mangled-name='kj_mechanism_assemble' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_assemble@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-65' name='out_report'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_get_solve_report' mangled-name='kj_mechanism_get_solve_report' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_get_solve_report@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-5' name='out_report'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_body_count' mangled-name='kj_mechanism_body_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_body_count@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-34' name='out_count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_joint_count' mangled-name='kj_mechanism_joint_count' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_joint_count@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-34' name='out_count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_body_get_pose' mangled-name='kj_body_get_pose' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_body_get_pose@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='body'/>
      <parameter type-id='type-id-68' name='out_pose'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_body_set_pose' mangled-name='kj_body_set_pose' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_body_set_pose@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='body'/>
      <parameter type-id='type-id-43' name='pose'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_body_set_fixed' mangled-name='kj_body_set_fixed' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_body_set_fixed@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='body'/>
      <parameter type-id='type-id-4' name='fixed'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_get_body_poses' mangled-name='kj_mechanism_get_body_poses' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_get_body_poses@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-68' name='poses'/>
      <parameter type-id='type-id-4' name='capacity'/>
      <parameter type-id='type-id-34' name='out_count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_get_value' mangled-name='kj_joint_get_value' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_get_value@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='joint'/>
      <parameter type-id='type-id-42' name='out_value'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_get_coordinates' mangled-name='kj_joint_get_coordinates' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_get_coordinates@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='joint'/>
      <parameter type-id='type-id-42' name='out_values'/>
      <parameter type-id='type-id-4' name='capacity'/>
      <parameter type-id='type-id-34' name='out_count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_get_joint_values' mangled-name='kj_mechanism_get_joint_values' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_get_joint_values@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-42' name='values'/>
      <parameter type-id='type-id-4' name='capacity'/>
      <parameter type-id='type-id-34' name='out_count'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_joint_get_state' mangled-name='kj_joint_get_state' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_joint_get_state@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='joint'/>
      <parameter type-id='type-id-66' name='out_state'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_validate' mangled-name='kj_mechanism_validate' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_validate@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-69' name='out_report'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='kj_mechanism_get_message' mangled-name='kj_mechanism_get_message' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_mechanism_get_message@@KJ_0'>
      <parameter type-id='type-id-1' name='mechanism'/>
      <parameter type-id='type-id-4' name='index'/>
      <parameter type-id='type-id-67' name='out_message'/>
      <return type-id='type-id-6'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/main/capi/guard.cpp' language='LANG_C_plus_plus_14'>
    <type-decl name='char' size-in-bits='8' id='type-id-49'/>
    <qualified-type-def type-id='type-id-49' const='yes' id='type-id-70'/>
    <pointer-type-def type-id='type-id-70' size-in-bits='64' id='type-id-10'/>
    <function-decl name='kj_last_error_message' mangled-name='kj_last_error_message' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='kj_last_error_message@@KJ_0'>
      <return type-id='type-id-10'/>
    </function-decl>
  </abi-instr>
</abi-corpus>
