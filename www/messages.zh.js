// Chinese for the messages the core writes, by code. Every problem, note and verdict of
// the core carries `code`, `params` (the values its text names, as text) and the English
// `message`; the template of its code names the same parameters in braces. A message
// without a known code (the page's own) is shown as it is. tests/messages.rs checks that
// every code the core uses has a template here, with the same parameters.

export const MESSAGES = {
  more_like_this: '……另有 {count} 个同类问题未列出（{code}：{example}）',
  state_coefficients_kept_as_text: '系数框中不是可用的系数组（{why}）：按文本保留',
  state_excluded_cut: '被排除的姿态超过 {max} 个：保留前 {max} 个',
  state_field_cut: '{name} 字段超过 {max} 个字符，已截断',
  state_field_unreadable: '保存的 {field} 无法读取（{detail}）：使用默认值',
  state_language_repaired: '语言未知：使用本页面的语言',
  state_mode_repaired: '模式“{mode}”未知：显示“拟合”',
  state_model_repaired: '显示的模型未知：显示 M2',
  state_text_dropped: '{name}（{chars} 个字符）超过保存状态或链接可容纳的 {max} 个字符，未保留',
  decimal_commas_ambiguous: '“{text}”有 {count} 个以逗号分隔的字段：这些是小数逗号吗（{first}，{second}）？未读取；请用分号、制表符或空格分隔数值，或使用小数点',
  row_extra_fields: '“{first_name} {second_name}”之后的 {count} 个字段被忽略：“{extra}”',
  reading_pitch_range: '倾斜仪俯仰角 β′ 必须严格介于 −90° 与 90° 之间',
  reference_pitch_range: '参考俯仰角 β 必须严格介于 −90° 与 90° 之间',
  argument_getter_threw: '{what} 无法读取：其取值函数抛出了异常（{why}）',
  accuracy_no_verdict: '用这些数据无法检验：没有模型能证明容差 {tolerance_deg}°（见问题：姿态太少、姿态未使标靶倾斜，或标靶不可能有的拟合）；设置预期每个姿态 σ ≈ 滚转 {roll_deg}°、俯仰 {pitch_deg}°。',
  insufficient_dof: '{model} 在 {poses} 个姿态下每个角度只剩 {dof} 个自由度（每个角度 {parameters} 个参数）：太少，无法估计离散度，因此不给结论；至少需要 {needed} 个姿态',
  insufficient_span: '各姿态的参考角只覆盖滚转 {roll_deg}°、俯仰 {pitch_deg}°：不使标靶倾斜的姿态只能检验某一姿态下的偏差，因此不给结论；请使标靶在每个轴上至少倾斜 {min_deg}°',
  insufficient_standard_errors: '用这些姿态无法计算 {model} 参数的标准误差（姿态不能确定它），因此不给结论',
  verdict_insufficient: '{model}：不给结论，这些数据无法检验（见其问题）',
  recommend_none_misread: '不建议任何模型：按另一种设置读取时数据拟合得好得多（见问题）',
  frame68_decimals_detected: '68 协议数值按 {used}（{decimals} 位小数）读取：若按 {other} 读取将达到 {max_deg}°，任何倾角都不可能如此（可在设置“68 协议小数点”中改为固定值）',
  frame68_out_of_range: '68 协议数值按 {used} 读取达到 {max_deg}°，任何倾角都不可能如此；按 {other} 读取则全部在 ±90° 之内（最大 {other_max_deg}°）：请把“68 协议小数点”设为 {other}',
  frame68_beyond_tilt: '68 协议数值达到 {max_deg}°，无论小数点在何处（SXXX.XX 或 SXX.XXX）都不可能是倾角：这些帧不是该传感器的倾角，或其输出另有设置',
  gsi_no_points: '此 GSI 文件未读出任何点：其 {count} 个点都没有坐标（字 81、82、83）',
  gsi_no_points_polar: '此 GSI 文件未读出任何点：其 {count} 个点都没有坐标（字 81、82、83）；其中 {polar} 个只有极坐标观测值（水平角、竖直角、斜距：字 21、22、31），本页面不将其换算为坐标——请从仪器导出坐标',
  sdr_no_points: '此 SDR33 文件未读出任何点：文件中有 {records}。点从坐标记录（08，任何派生代码：KI、TP 等）读取；02 记录是仪器测站',
  sdr_no_points_observations: '此 SDR33 文件未读出任何点：文件中有 {records}。点从坐标记录（08，任何派生代码）读取；其观测记录（09：角度与距离）在此不换算为坐标——请从仪器导出坐标（08 记录）',
  sdr_other_records: '不含点坐标的记录，已跳过：{records}',
  sdr_records_read: '读取了 {count} 条坐标记录：{records}',
  sdr_stations_skipped: '跳过测站记录（仪器，不是反射片）：{records}',
  south_other_records: '未指明点、也不含坐标的记录，已跳过：{records}',
  south_no_points: '此南方系列记录文件未读出任何点：其中有 {stations} 条测站记录以及 {records}。点从点行（SC、SS、SO、PT、FS、BS）及其后的坐标行（NEZ 或 ENZ）读取',
  accuracy_not_measurable: '无法检验：设置（每个姿态 σ ≈ 滚转 {roll_deg}°、俯仰 {pitch_deg}°，3σ 超出容差 {tolerance_deg}°）与残差（最佳模型的 95%：{best_deg}）都不能证明该容差，增加姿态也不能：每个姿态的噪声须低于 {sigma_deg}°，需要更精确的参考值（更近的测站、更精密的全站仪）或更精密的倾斜仪。',
  accuracy_needs_poses: '尚不能检验：设置（每个姿态 σ ≈ 滚转 {roll_deg}°、俯仰 {pitch_deg}°，3σ 超出容差 {tolerance_deg}°）与残差（最佳模型的 95%：{best_deg}）都未证明该容差。按此离散程度，共约 {poses} 个姿态即可证明。',
  accuracy_shown_by_data: '测量设置预期每个姿态 σ ≈ 滚转 {roll_deg}°、俯仰 {pitch_deg}°，对容差 {tolerance_deg}° 而言过粗，但残差显示的噪声小得多：数据证明了该容差，结论以数据为准。',
  implausible_mirrored: '{model} 使一个轴成镜像（{detail}），安装在标靶上的传感器不可能如此：点坐标中的 N 与 E 可能颠倒（请检查“坐标列顺序”或文件表头），或传感器某轴反装（若确实如此安装，请确认“传感器轴确为反装”）',
  implausible_quarter_turn: '{model} 使传感器绕竖直轴转动 ψ = {psi_deg}°，约四分之一圈，这不是安装误差：读数可能是另一种类型（原始轴倾角 θx、θy 或角度 α′、β′：请检查“读数类型”），或倾斜仪两轴互换，或点坐标中的 N 与 E 颠倒',
  implausible_half_turn: '{model} 使传感器绕竖直轴转动 ψ = {psi_deg}°，约半圈：两轴读数均反向。请检查传感器的安装与符号设置；若确实调转安装，请确认“传感器轴确为反装”',
  implausible_scale: '{model} 对{axis}的比例为 {k}，远离安装传感器应有的 ±1：该轴上读数与参考值互不跟随。读数可能是另一种类型（请检查“读数类型”），或倾斜仪两轴互换，或点坐标中的 N 与 E 颠倒',
  verdict_implausible: '{model} 是标靶不可能有的拟合（见其问题）：无论残差如何（滚转 ±{roll_deg}°、俯仰 ±{pitch_deg}°，95%）均不通过',
  noise_agrees: '残差离散度 σ ≈ 滚转 {data_roll_deg}°、俯仰 {data_pitch_deg}°；测量与倾斜仪设置预期每个姿态 σ ≈ {settings_roll_deg}°、{settings_pitch_deg}°（拟合优度 {gof}）：两者一致，结论以残差为准',
  noise_pessimistic: '残差离散度 σ ≈ 滚转 {data_roll_deg}°、俯仰 {data_pitch_deg}°；测量与倾斜仪设置预期每个姿态 σ ≈ {settings_roll_deg}°、{settings_pitch_deg}°（拟合优度 {gof}，某一角度低至 1/{factor}）：结论以残差为准，它们是仪器实际达到的精度；σ 设置过于保守（请按仪器实际精度调低）',
  noise_optimistic: '残差离散度 σ ≈ 滚转 {data_roll_deg}°、俯仰 {data_pitch_deg}°；测量与倾斜仪设置预期每个姿态 σ ≈ {settings_roll_deg}°、{settings_pitch_deg}°（拟合优度 {gof}，某一角度高达 {factor} 倍）：结论以残差为准；模型遗漏了系统性误差，或仪器精度低于设置',
  refit_as_tilts: '若把读数按原始轴倾角 θx、θy 而非角度读取（设置“读数类型”），读数拟合 {model} 的 RMS 为 滚转 {roll_deg}°、俯仰 {pitch_deg}°（按当前读取方式，标靶可能有的最佳拟合 {now_model} 残差为 {now_roll_deg}°、{now_pitch_deg}°）：请更改该设置',
  refit_as_angles: '若把读数按角度 α′、β′ 而非原始轴倾角读取（设置“读数类型”），读数拟合 {model} 的 RMS 为 滚转 {roll_deg}°、俯仰 {pitch_deg}°（按当前读取方式，标靶可能有的最佳拟合 {now_model} 残差为 {now_roll_deg}°、{now_pitch_deg}°）：请更改该设置',
  refit_north_east: '若交换点坐标中的 N 与 E（设置“坐标列顺序”或文件表头），数据拟合 {model} 的 RMS 为 滚转 {roll_deg}°、俯仰 {pitch_deg}°（按当前读取方式，标靶可能有的最佳拟合 {now_model} 残差为 {now_roll_deg}°、{now_pitch_deg}°）：按当前读取方式点坐标成镜像',
  refit_axes_swapped: '若交换倾斜仪两轴（交换两列读数），数据拟合 {model} 的 RMS 为 滚转 {roll_deg}°、俯仰 {pitch_deg}°（按当前读取方式，标靶可能有的最佳拟合 {now_model} 残差为 {now_roll_deg}°、{now_pitch_deg}°）：传感器可能转了 90° 安装，或其两列顺序相反',
  accuracy_measurable: '可测：预期噪声（参考值与倾斜仪）σ ≈ 滚转 {roll_deg}°、俯仰 {pitch_deg}°；3σ 在容差 {tolerance_deg}° 之内。',
  accuracy_reference_unknown: '参考值 σ 未知（直接给定角度）；仅按倾斜仪 σ {inclinometer_sigma_deg}°，3σ = {three_sigma_deg}°，容差 {tolerance_deg}°。',
  apply_reading_range: '读数必须为有限值且 |滚转| < 90°',
  apply_undefined: '该读数无法修正',
  argument_malformed: '{what}：{detail}',
  argument_not_json: '{what} 无法按 JSON 读取（{why}）',
  coefficients_malformed: '不是有效的系数组：{detail}',
  coefficients_not_object: '系数必须是系数组对象',
  columns_by_header: '按表头名称读取各列（列顺序设置不适用）',
  grid_swapped: '读作 E 的值像北坐标（7 位整数），读作 N 的值像东坐标（6 位整数）：N 与 E 是否颠倒？颠倒会使标靶成镜像并改变滚转角的符号；请检查列顺序或表头',
  handedness: '坐标按东、北、高读取：Z 向上的右手坐标系；把北坐标当作东坐标会使标靶成镜像并改变滚转角的符号',
  header_not_recognised: '未能识别表头名称：按列顺序设置读取各列',
  header_x_east: '表头中的 X、Y 按 X = 东、Y = 北读取；若文件采用中国测量惯例，请选择“X = 北”',
  header_x_north: '表头中的 X、Y 按 X = 北、Y = 东读取（中国测量惯例）；若文件的 X 为东，请选择“X = 东”',
  record_coordinates: '应为以逗号分隔的三个坐标，实际有 {count} 个字段',
  record_without_point: '坐标行之前没有点行；该行被忽略',
  sdr_east_north: '坐标记录按 E、N 读取（文件头为 E-N）',
  sdr_north_east: '坐标记录按 N、E 读取（文件头为 N-E）',
  sdr_order_unknown: '文件头未说明坐标顺序：按 N、E 读取（SDR33 默认）',
  stations_skipped: '跳过 {count} 条测站记录（测站不是反射片）',
  dataset_not_object: '数据集必须是含有 poses 数组的对象',
  ddd_mmss_out_of_range: '“{value}”不是 DDD.MMSS 格式：分和秒必须小于 60',
  dms_out_of_range: '“{value}”：分和秒必须在 0–60 之间，符号写在最前',
  dms_too_many_parts: '“{value}”多于度、分、秒三部分',
  dms_unreadable: '“{value}”不是 度°分′秒″ 格式的角度',
  exclusion_changes_parameters: '排除姿态 {poses} 会改变参数；使用全部姿态时：{parameters}',
  field_empty: '空字段',
  fit_singular: '{what}：读数变化不足，无法确定参数（奇异拟合）',
  log_needs_whole_module: '传感器日志由完整模块读取（此模块只读取按姿态输入的读数）',
  log_y_without_x: 'Y 值之前没有 X 值；该行已忽略',
  frame68_checksum: '68 协议帧校验和错误（计算值 {expected}，收到 {found}）：该帧已拒收',
  frame68_truncated: '68 协议帧不完整（缺 {missing} 个字节）：该帧已拒收',
  frame68_not_bcd: '68 协议帧的数值不是 BCD 码（某位大于 9）：该帧已拒收',
  frame68_garbage: '已跳过 {bytes} 个不属于 68 协议帧的字节（首次出现在第 {first} 行）',
  log_setting_invalid: '{field} = {value} 超出范围；使用 {default}',
  log_lines_skipped: '日志中有 {count} 行不含读数，已跳过（第一行为第 {first} 行）',
  plateau_edit_invalid: '第 {edit} 项平台编辑指向第 {plateau} 个平台，无法这样修改（共有 {count} 个）；已跳过该编辑',
  log_count_mismatch: '日志中有 {plateaus} 个静止平台，而测量了 {poses} 个姿态：请合并、拆分或删除平台（或修改平台设置）直到两者一致；在此之前不配对任何读数',
  fit_too_few_poses: '{what}：至少需要 {needed} 个可用姿态，现有 {got} 个',
  four_point_without_d: '选择了四点坐标系，但缺少反射片 d',
  frame_coincident: '反射片 {first} 与 {second} 重合：无法建立坐标系',
  frame_collinear: '反射片 a、b、c 共线：无法建立坐标系',
  frame_not_finite: '反射片坐标不是有限数值（或大到无法计算）',
  gsi_coordinate_before_id: '坐标出现在任何点号（字 11）之前',
  gsi_data_unreadable: '数据“{data}”不是数字',
  gsi_point_incomplete: '点 {point} 缺少东坐标、北坐标或高程（字 81、82、83）',
  gsi_units_code: '单位代码“{code}”不是长度单位（0、1、6、7 或 8）',
  gsi_word_index: '“{word}”不以两位字索引开头',
  gsi_word_length: '“{word}”有 {count} 个数据字符（应为 8 或 16）：被截断？',
  gsi_word_short: '“{word}”太短或不是 ASCII',
  gsi_word_sign: '“{word}”第 7 位没有符号',
  input_not_object: '输入必须是对象 { points, readings, references, options }',
  m3_k_poorly_determined: 'M3：这些姿态对 K 的约束很弱（有标准差大于 0.05）：请绕两个轴倾斜试验架',
  m3_readings_correlated: 'M3：各姿态的读数 α′ 与 β′ 同步变化（相关系数 {correlation}）：无法区分 K 的两列；请分别绕两个轴独立倾斜',
  m4_not_separable: 'M4：这些姿态无法区分 δα、δβ 与 ψ（倾斜在两个轴上的跨度太小）；得到的旋转只是同样吻合的众多解之一',
  m4_psi_poorly_determined: 'M4：这些姿态对 ψ 的约束很弱（σ ≈ {sigma_deg}°）：请在更大范围内绕两个轴倾斜试验架',
  m4_too_few_poses: 'M4：这些姿态无法确定安装旋转（至少需要两个姿态不同的位置）；现有 {count} 个',
  m4_undetermined: 'M4：这些姿态无法确定安装旋转（至少需要两个姿态不同的位置）',
  unit_looks_dms: '“{value}”不是所选单位下的数值：它可读作度、分、秒；请选择单位“度°分′秒″”',
  unit_looks_gon: '“{value}”不是所选单位下的数值：它可读作 gon；请选择单位 gon（数字不要带后缀）',
  verdict_within: '{model} 修正后的读数精度为 滚转 ±{roll_deg}°、俯仰 ±{pitch_deg}°（95%）：在容差 {tolerance_deg}° 之内',
  verdict_beyond: '{model} 修正后的读数精度为 滚转 ±{roll_deg}°、俯仰 ±{pitch_deg}°（95%）：超出容差 {tolerance_deg}°',
  number_mixed_decimal_marks: '“{value}”同时使用了小数点和小数逗号',
  number_not_finite: '“{value}”不是有限数值',
  number_unreadable: '“{value}”不是数字',
  parameter_missing: '缺少参数 {name}',
  parameter_not_finite: '参数 {name} 不是有限数值',
  point_letter_missing: '其他点号带有反射片字母 a–d，而此点号没有；该行被忽略',
  point_row_too_few_fields: '应为“{expected}”，实际有 {count} 个字段',
  points_left_over: '按每组 {per_pose} 个分组后剩余 {count} 个点：点号没有反射片字母，因此按顺序分组',
  points_need_whole_module: '反射片点位由完整模块读取（此模块只读角度表）；这些点被忽略',
  pose_id_duplicate: '姿态号重复：该姿态未被使用',
  pose_malformed: '第 {index} 个姿态格式错误：{detail}',
  pose_repeated: '姿态 {pose} 重复（首次在第 {first} 行）；该行被忽略',
  poses_not_array: 'dataset.poses 必须是数组',
  reading_malformed: '第 {index} 个读数格式错误：{detail}',
  reading_missing: '该姿态没有倾斜仪读数',
  reading_not_finite: '倾斜仪读数不是有限数值',
  reading_roll_range: '倾斜仪滚转角 α′ 必须严格介于 −90° 与 90° 之间',
  readings_not_array: '读数必须是数组或文本',
  recommend_best: '{model} 对留出姿态的预测最好：留一 RMS {rms_deg}°（滚转与俯仰合计）',
  recommend_simpler: '{model} 参数更少，且对留出姿态的预测与最佳模型（{best_model}）相差不超过 5%：留一 RMS {rms_deg}° 对 {best_rms_deg}°',
  reference_and_reflectors: '该姿态也有反射片：使用反射片坐标系，忽略此参考角',
  reference_horizontal: '参考滚转角 α 为 ±90°：屏幕处于水平',
  reference_missing: '读数没有参考值：该姿态既无反射片也无参考角',
  reference_none: '没有参考值：请给出反射片或参考角',
  reference_not_finite: '参考角不是有限数值',
  reference_roll_range: '参考滚转角 α 必须严格介于 −90° 与 90° 之间',
  reflector_count_invalid: '每姿态反射片数必须为 3 或 4，而不是 {count}；使用 4',
  reflector_derived: '缺少反射片 {letter}：由其余三个反射片和标靶的矩形推算',
  reflector_d_missing: '缺少反射片 d（选择了每姿态 4 个反射片）；使用 a、b、c',
  reflector_d_off_plane: '反射片 d 偏离 a、b、c 平面 {off_mm} mm（容差 {tolerance_mm} mm）：请检查反射片',
  reflector_repeated: '姿态 {pose} 的反射片 {reflector} 重复（首次在第 {first} 行）；该行被忽略',
  reflectors_missing: '缺少反射片 {missing}：该姿态没有参考值',
  reflectors_not_in_build: '此构建不读取反射片（未启用 points 功能）',
  rigid_check_failed: '刚体检查：距离 {pair} 偏离所有姿态中位数 {deviation_mm} mm（容差 {tolerance_mm} mm）；反射片 {suspect} 可能照准有误',
  row_too_few_fields: '应为“姿态号 {first} {second}”，实际有 {count} 个字段',
  set_angle_unit: '系数组的 angle_unit 必须为 deg、gon、mrad 或 arcsec',
  set_format: '不是系数组：format 必须为“{format}”',
  set_k_b_not_finite: '参数 K 与 b 必须为有限数值',
  set_model_unknown: '未知模型“{model}”：应为 M0 … M4',
  set_version: '不支持系数组版本 {version}（本工具读取版本 {supported}）',
  setting_malformed: '{field} 格式错误（{detail}）；使用默认值',
  setting_nonnegative_deg: '{field} 必须是 ≥ 0 的度数；使用默认值 {default}',
  setting_positive_deg: '{field} 必须是正的度数；使用默认值 {default}',
  setting_positive_mm: '{field} 必须是正的毫米数；使用默认值 {default}',
  state_malformed: '链接中的状态无效：{detail}',
  state_version: '不支持链接版本 {version}（本页面读取版本 {supported}）',
  survey_distance: '测量距离必须为正的米数',
  survey_station: '测站坐标必须为有限数值',
  survey_values: '测量精度值必须为有限的非负数',
  synth_noise: '噪声不能为负',
  synth_not_finite: '每个设置都必须是有限数值',
  synth_poses: '姿态数必须在 1 到 200000 之间',
  synth_reflectors: '反射片数必须为 3 或 4',
  synth_size: '反射片半宽与半高必须为正',
  synth_tilt_range: '倾斜范围必须在 0° 到 60° 之间',
  text_not_string: '{key} 必须是字符串',
  tilt_not_finite: '倾角不是有限数值',
  tilt_out_of_range: '倾角必须严格介于 −90° 与 90° 之间',
  tilts_inconsistent: 'sin²θx + sin²θy 超过 1：没有任何姿态能给出这两个倾角',
  too_few_poses: '只有 {count} 个可用姿态：至少需要 2 个才能拟合',
  // The page's own messages (www/share.js), by the code it gives them.
  link_damaged: '链接已损坏',
  link_too_much_data: '链接中的数据超过本页面可接受的大小',
  link_too_long: '链接太长',
  link_not_calibration: '这不是标定链接',
  link_version: '本页面不支持链接版本 {version}',
  link_too_large: '数据太大，无法放入链接（{count} 个字符；最多 {max} 个）',
};

/** What a message's `context` parameter (the part it is about) is called. */
const CONTEXT = { reflectors: '反射片', 'inclinometer tilts': '倾斜仪倾角', coefficients: '系数' };

/** Words the core names things by (angles, columns, units, separators, formats), in
 * Chinese: `translateTerm` replaces them where they stand as whole words. */
const TERMS = {
  roll: '滚转', pitch: '俯仰', degrees: '度', arcsec: '角秒', id: '点号', code: '编码', ignored: '忽略',
  blank: '空白', tab: '制表符', comma: '逗号', semicolon: '分号', table: '表格', south: '南方记录', cass: 'CASS', gsi: 'GSI', sdr33: 'SDR33', word: '字',
};
const TERM = new RegExp(`(?<![A-Za-z])(${Object.keys(TERMS).join('|')})(?![A-Za-z])`, 'g');

/** `text` with the core's English terms in Chinese ("M0 roll" → "M0 滚转"). */
export function translateTerm(text) {
  return String(text ?? '').replace(TERM, (w) => TERMS[w]);
}

/** Parameters that name a part of the data in the core's words. */
const TERM_PARAMS = new Set(['what', 'field', 'angle', 'axis', 'first_name', 'second_name']);

/** A message (`{ code, params, message }`) in Chinese; its English text when its code
 * is unknown, and a plain string as it is. */
export function translateMessage(m) {
  if (m === null || typeof m !== 'object') return String(m ?? '');
  const template = MESSAGES[m.code];
  if (template === undefined) return String(m.message ?? '');
  const params = m.params ?? {};
  let text = template.replace(/\{(\w+)\}/g, (whole, k) => {
    if (!(k in params)) return whole;
    return TERM_PARAMS.has(k) ? translateTerm(params[k]) : String(params[k]);
  });
  if (params.context) text = `${CONTEXT[params.context] ?? params.context}：${text}`;
  if (params.then === 'defaults_used') text += '；使用默认值';
  return text;
}

export const MESSAGE_COUNT = Object.keys(MESSAGES).length;
