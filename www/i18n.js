// English and Chinese (zh-CN). Static labels carry data-i18n keys (English is read from
// the page itself); dynamic texts use t(); messages from the core are translated by
// pattern (messages.zh.js), falling back to English for anything not listed.
import { translateMessage } from './messages.zh.js';

const ZH = {
  title: '倾斜仪安装误差标定', language: '语言',
  subtitle: '顶管导向双相机标靶中的双轴倾斜仪，依据全站仪反射片测量进行标定。所有计算都在本页面内完成，不向任何地方发送数据。',
  mode_fit: '标定（拟合）', mode_verify: '验证系数', mode_apply: '应用系数', copy_link: '复制链接', undo: '撤销', clear: '清空输入',
  offline_copy: '下载离线版', example: '示例', example_paper: '论文表 2（参考角）', example_synthetic: '合成反射片数据（生成器）',
  load_example: '载入示例', points_format: '坐标格式', fmt_auto: '自动（表格或 GSI）', fmt_table: '表格：点号与坐标',
  columns: '坐标列顺序', reflectors: '每个姿态的反射片数', reading_kind: '读数类型', kind_angles: '角度 α′ β′', kind_tilts: '原始倾角 θx θy',
  reading_unit: '读数单位', reference_unit: '参考角单位', frame: '参考坐标系', frame_three: '三点法 (a, b, c)', frame_four: '四点平面 (a, b, c, d)',
  tolerance: '容差 (°)', accuracy_summary: '仪器精度（用于参考值不确定度与拟合优度）', angle_sigma: '全站仪测角 σ (″)', dist_sigma: '测距 σ (mm)',
  dist_ppm: '测距 σ (ppm)', distance: '测站至标靶距离 (m)', point_sigma: '或各向同性点位 σ (mm)', incl_sigma: '倾斜仪 σ (°)',
  ref_sigma: '直接给定参考角的 σ (°)', rigid_tol: '刚体检查容差 (mm)', in_points: '反射片坐标', in_points_hint: '点号 E N H，单位米（点号如 1a 1b 1c 1d，或按顺序），或 GSI',
  in_readings: '倾斜仪读数', in_readings_hint: '姿态号 滚转 俯仰；重复的姿态号取平均', in_references: '参考角（代替反射片）', in_references_hint: '姿态号 滚转角 α 俯仰角 β',
  open_file: '打开文件…', preview: '输入的读取方式（预览）', coefficients: '系数组', load_coefficients: '载入系数文件…', coef_from_fit: '使用上次拟合的模型',
  apply_title: '修正读数', job: '工程与仪器', inst_inclinometer: '倾斜仪', inst_total_station: '全站仪', inst_target: '标靶', inst_operator: '操作员', inst_notes: '备注',
  export_json: '下载系数组 (JSON)', export_csv: '下载残差表 (CSV)', print: '打印标定报告', problems: '输入中的问题', comparison: '模型比较', parameters: '参数',
  residual_table: '残差表', residual_hint: '（论文表 2 的格式；差值 = 参考值 − 修正值）', model: '模型', plots: '图', poses_title: '姿态与参考值质量',
  conventions: 'α 滚转角绕标靶 X 轴（a→b）转动，β 俯仰角绕标靶 Y 轴（屏幕法线）转动，γ 方位角绕竖直轴转动。R = Ry(β)·Rx(α)·Rz(γ)。',
  simulator: '仿真器', simulator_hint: '（论文 §2.1：标靶处于随机姿态，倾斜仪具有已知安装误差；相同种子在任何浏览器中得到相同数据）',
  sim_poses: '姿态数', sim_range: '倾斜范围 ± (°)', sim_da: 'δα (°)', sim_db: 'δβ (°)', sim_psi: 'ψ 方位 (°)', sim_scale: '比例误差', sim_reflectors: '反射片数',
  sim_point_sigma: '测量噪声 σ (mm)', sim_reading_sigma: '倾斜仪噪声 σ (°)', sim_seed: '随机种子', sim_run: '生成并标定',
  flag_rule: '⚑ 标记：|外部学生化残差| > 3（M0、M2、M3），或留一残差 > 其他姿态留一残差 RMS 的 3 倍（M1、M4）。取消“使用”可排除该姿态，此时显示其预测残差。',
  printed: '打印日期', sig_calibrated: '标定人', sig_checked: '校核人', sig_approved: '批准人',
  footer: '方法：面向双相机标靶的倾斜仪安装误差补偿方法（式 9–13），采用本项目的约定；约定见仓库 README 与上方“姿态”一节。',
  // Dynamic texts.
  plot_roll: 'α 滚转角', plot_pitch: 'β 俯仰角', plot_fit_title: '读数与参考值', plot_residuals: '各姿态残差', plot_pose: '姿态', download_svg: '下载 SVG',
  sim_about_x: '绕标靶 X 轴', sim_about_y: '绕标靶 Y 轴', sim_about_z: '方位，绕竖直轴', sim_from_k: '由 K 推得', sim_scale_row: '比例误差 (k − 1)',
  sim_parameter: '参数', sim_true: '真值', sim_recovered: '恢复值', sim_from: '来源',
  input_points: '反射片坐标', input_readings: '读数', input_references: '参考角', input_options: '选项', input_dataset: '数据集', input_coefficients: '系数', input_link: '链接', input_simulator: '仿真器',
  where_line: '第', where_pose: '姿态', where_field: '字段', four_vs_three: '四点与三点之差', rigid: '刚体检查',
  'label_paper-table2': '论文表 2（按原文的参考角与读数）', label_synthetic: '内置生成器生成的合成反射片数据（非实测）', simulated_label: '仿真数据，非实测',
  no_problems: '未发现问题。', recommended: '推荐', none_fitted: '没有模型能够拟合。', pass: '通过', fail: '未通过', not_fitted: '未拟合',
  col_model: '模型', col_rms: 'RMS', col_max: '最大 |·|', col_loo_rms: '留一 RMS', col_loo_max: '留一最大', col_fit_tol: '拟合 ≤ 容差', col_loo_tol: '留一 ≤ 容差',
  col_gof: '拟合优度', col_flags: '标记', reading: '读数', corrected: '修正值', reference: '参考值', difference: '差值', loo_diff: '留一差值', use: '使用',
  roll: 'α 滚转角（绕标靶 X 轴）', pitch: 'β 俯仰角（绕标靶 Y 轴）', status: '状态', used: '已使用', excluded: '已排除', against_tol: '对照容差',
  leave_one_out: '留一法', page_rows: '行', prev: '上一页', next: '下一页', link_copied: '链接已复制', link_chars: '个字符', link_failed: '无法生成链接',
  link_loaded: '已从链接载入。之前的本地工作已保留，可用“撤销”恢复。', link_refused: '链接被拒绝', restored: '已恢复上次的工作（自动保存）。',
  model_M0: '平均偏差（论文的现有方法）', model_M1: '误差补偿矩阵 δ（式 9–12）', model_M2: '逐轴线性（式 13，论文模型）', model_M3: '耦合仿射 K·[α′, β′] + b', model_M4: '安装旋转 Q（Wahba，精确）',
  grouping_by_id: '按点号分组', grouping_by_order: '按顺序分组', preview_points: '读取点数', preview_poses: '姿态', preview_format: '格式', preview_columns: '列',
  preview_readings: '读数行', preview_reading_poses: '平均后的姿态', preview_separator: '分隔符', preview_header: '表头', unit: '单位',
  verify_pass: '该系数组在这些姿态上通过容差', verify_fail: '该系数组在这些姿态上未通过容差', apply_id: '编号', apply_reading: '读数 α′, β′ (°)', apply_corrected: '修正后 α, β (°)',
  coef_loaded: '已载入系数组', coef_invalid: '系数组不是有效的 JSON', sample_stats: '样本', undo_done: '已撤销', cleared: '已清空（可撤销）', example_loaded: '已载入示例（可撤销）',
};

const EN_DYNAMIC = {
  plot_roll: 'α roll', plot_pitch: 'β pitch', plot_fit_title: 'reading vs reference', plot_residuals: 'residual per pose', plot_pose: 'pose', download_svg: 'Download SVG',
  sim_about_x: 'about target X', sim_about_y: 'about target Y', sim_about_z: 'heading, about the vertical', sim_from_k: 'implied by K', sim_scale_row: 'scale error (k − 1),',
  sim_parameter: 'parameter', sim_true: 'true', sim_recovered: 'recovered', sim_from: 'from',
  input_points: 'points', input_readings: 'readings', input_references: 'references', input_options: 'options', input_dataset: 'dataset', input_coefficients: 'coefficients', input_link: 'link', input_simulator: 'simulator',
  where_line: 'line', where_pose: 'pose', where_field: 'field', four_vs_three: '4 vs 3', rigid: 'rigid',
  'label_paper-table2': "The paper's Table 2 (reference angles and readings as printed)", label_synthetic: 'Synthetic reflector data made by the built-in generator (not measured)', simulated_label: 'Simulated data, not measured',
  no_problems: 'No problems found.', recommended: 'Recommended', none_fitted: 'No model could be fitted.', pass: 'pass', fail: 'fail', not_fitted: 'not fitted',
  col_model: 'Model', col_rms: 'RMS', col_max: 'max |·|', col_loo_rms: 'LOO RMS', col_loo_max: 'LOO max', col_fit_tol: 'fit ≤ tol.', col_loo_tol: 'LOO ≤ tol.',
  col_gof: 'goodness of fit', col_flags: 'flags', reading: 'reading', corrected: 'corrected', reference: 'reference', difference: 'difference', loo_diff: 'LOO diff.', use: 'use',
  roll: 'α roll (滚转角, about target X)', pitch: 'β pitch (俯仰角, about target Y)', status: 'status', used: 'used', excluded: 'excluded', against_tol: 'against tolerance',
  leave_one_out: 'leave-one-out', page_rows: 'rows', prev: 'previous', next: 'next', link_copied: 'Link copied', link_chars: 'characters', link_failed: 'Could not make a link',
  link_loaded: 'Loaded from the link. Your previous local work is kept: Undo brings it back.', link_refused: 'Link refused', restored: 'Restored your last work (autosave).',
  model_M0: 'Mean offset (the paper\'s existing method)', model_M1: 'Error matrix δ (eqs. 9–12)', model_M2: 'Per-axis linear (eq. 13, the paper\'s model)',
  model_M3: 'Coupled affine K·[α′, β′] + b', model_M4: 'Mounting rotation Q (Wahba, exact)',
  grouping_by_id: 'grouped by point id', grouping_by_order: 'grouped by order', preview_points: 'points read', preview_poses: 'poses', preview_format: 'format', preview_columns: 'columns',
  preview_readings: 'reading lines', preview_reading_poses: 'poses after averaging', preview_separator: 'separator', preview_header: 'header', unit: 'unit',
  verify_pass: 'This coefficient set passes the tolerance on these poses', verify_fail: 'This coefficient set fails the tolerance on these poses',
  apply_id: 'id', apply_reading: 'reading α′, β′ (°)', apply_corrected: 'corrected α, β (°)', coef_loaded: 'Coefficient set loaded', coef_invalid: 'The coefficient set is not valid JSON',
  sample_stats: 'samples', all_poses: 'all poses', print_summary: 'Data', undo_done: 'Undone', cleared: 'Cleared (Undo brings it back)', example_loaded: 'Example loaded (Undo brings back what was there)',
};

const EN_STATIC = {};
let lang = 'en';

export function currentLang() {
  return lang;
}

/** Dynamic text by key. */
export function t(key) {
  return (lang === 'zh-CN' ? ZH[key] : undefined) ?? EN_DYNAMIC[key] ?? EN_STATIC[key] ?? key;
}

/** A message from the core, in the current language. */
export function msg(text) {
  return lang === 'zh-CN' ? translateMessage(text) : text;
}

/** Sets the page language and remembers it. */
export function setLang(value) {
  lang = value === 'zh-CN' ? 'zh-CN' : 'en';
  document.documentElement.lang = lang;
  for (const el of document.querySelectorAll('[data-i18n]')) {
    const key = el.dataset.i18n;
    if (!(key in EN_STATIC)) EN_STATIC[key] = el.textContent;
    const text = lang === 'zh-CN' ? (ZH[key] ?? EN_STATIC[key]) : EN_STATIC[key];
    // Unchanged text is left alone (no style or layout work for English at start-up).
    if (el.textContent !== text) el.textContent = text;
  }
  try { localStorage.setItem('inclinocal.lang', lang); } catch { /* private mode */ }
}

export function rememberedLang() {
  try { return localStorage.getItem('inclinocal.lang'); } catch { return null; }
}
