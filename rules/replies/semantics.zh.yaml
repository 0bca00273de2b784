# 语义分析的拒绝和反问，中文版（grammar/messages.py 读取并检查；英文版在 semantics.en.yaml）。
# The semantics' refusals and questions back in Chinese, key for key as semantics.en.yaml:
# the keys and each one's {fields} are fixed by grammar/messages.py; a field that is a word
# of the sentence is filled in with the user's Chinese word at that place (拿, 红罐子), a
# word of the lexicon with its Chinese word from rules/lexicon/zh/. line:column and the
# caret are added by grammar/errors.py.
schema: 1
language: zh

messages:
  # --- 动作、条件、步骤 (grammar/_semantics_actions.py) ---------------------------------
  action_claimed:
    message: "你做的动作要放在“如果”分句里说"
    hint: "请说它会带来什么：“如果你按开始键，微波炉就会加热。”"
  no_action:
    message: "“{verb}”不是机器人能做的动作"
    hint: "请说一个动作：按、打开、关上、放"
  stops_not_gerund:
    message: "“{word}……会停止……”：前面要说一个动作"
    hint: "请说：“按暂停键会停止加热。”"
  starts_not_gerund:
    message: "“{word}……会开始……”：前面要说一个动作"
    hint: "请说：“按开始键会开始加热。”"
  only_if_modal: "“你{modal}……只有……”：请说“只有……的时候，你才能……”"
  while_alone:
    message: "“……的时候不要……”只能禁止单独一个动作"
    hint: "请单独说成一句话：“微波炉在加热的时候，不要打开微波炉的门。”"
  purpose_alone:
    message: "“……开始/停止……”说的是一个动作的用途"
    hint: "请单独说成一句话：“按暂停键停止加热。”"
  purpose_prohibited:
    message: "“不要……来……”：请说这个动作会带来什么"
    hint: "请说：“按暂停键停止加热。”"
  purpose_one_action:
    message: "“……开始/停止……”前面只能是对一个东西做的一个动作"
    hint: "请说：“按开始键开始加热。”"
  starter_unsaid_purpose:
    message: "“开始{word}”：没有说是什么在{word}"
    hint: "请说出来：“如果你按开始键，微波炉就会加热。”（或者在词典里给这个名词加上“of:”）"
  starter_unsaid_starts:
    message: "“……开始{word}”：没有说是什么在{word}"
    hint: "请说出来：“如果你按开始键，微波炉就会加热。”（或者在词典里给这个名词加上“of:”）"
  while_without_prohibition:
    message: "“……的时候”只能跟在“不要……”的句子里"
    hint: "请说：“微波炉在加热的时候，不要打开微波炉的门。”"
  not_a_fluent:
    message: "“{word}”不是一个东西能变成的状态"
    hint: "请说一个状态，比如“热”或“开着”"
  procedure_not_to:
    message: "“{to}{verb}……，”：教一套步骤要用“要……”开头"
    hint: "请说：“要加热食物，打开微波炉的门，……，然后按开始键。”"
  procedure_of_action:
    message: "“{verb}”是机器人本来就会做的动作"
    hint: "请教一个不是动作的任务的步骤，比如“要加热食物，……”"
  step_not_action:
    message: "步骤的第{number}步不是一个动作"
    hint: "请把每一步说成一个任务：“打开门”、“按开始键”"
  step_forbids:
    message: "步骤的第{number}步是在禁止或者等待"
    hint: "请说每一步要做什么：“关上门”"
  step_not_known:
    message: "步骤的第{number}步“{verb}”不是机器人会做的动作"
    hint: "请说一个机器人会做的动作：打开、关上、把……放进……、按"
  make_one_thing:
    message: "“{verb}”后面要说一个东西和它要变成的状态"
    hint: "请说：“使牛奶变热。”"
  make_needs_state:
    message: "“{verb}……”后面要说这个东西要变成什么状态"
    hint: "请说：“使牛奶变热。”"
  make_not_fluent:
    message: "“{word}”不是一个任务能带来的状态"
    hint: "请说一个状态，比如“热”或“开着”"
  make_no_task:
    message: "我不知道有哪个任务能让东西变成“{word}”"
    hint: "请在词典里加一个目标是 {goal} 的动词（比如加热：hot(Theme)）"
  stopped_by_action:
    message: "让一个状态停止的必须是一个动作"
    hint: "请说是哪个动作：“如果你按暂停键，微波炉就会停止加热。”"
  started_by_action:
    message: "让一个状态开始的必须是一个动作"
    hint: "请说是哪个动作：“如果你按开始键，微波炉就会开始加热。”"
  gerund_no_state_stops:
    message: "词典里没有“{word}”这个会停止的状态"
    hint: "请说一个词典里定义了状态的过程，比如“加热”（heat: state heating(Subject)）"
  gerund_no_state_starts:
    message: "词典里没有“{word}”这个会开始的状态"
    hint: "请说一个词典里定义了状态的过程，比如“加热”（heat: state heating(Subject)）"
  only_if_one_state: "“只有……的时候”后面请说一个状态：“只有微波炉不在加热的时候”"

  # --- 整个句子 (grammar/_semantics_boxes.py) ------------------------------------------
  too_many_referents:
    message: "这句话提到的东西超过了{count}个"
    hint: "请分成几句话来说"

  # --- 分句 (grammar/_semantics_clauses.py) --------------------------------------------
  task_not_happening:
    message: "“{verb}”是一个任务，不是会自己发生的事"
    hint: "要禁止一个任务，请说“不要……”"
  task_not_happening_rule:
    message: "“{verb}”是一个任务，不是会自己发生的事"
    hint: "规则的主句要说会发生什么：“一个物体会掉下来”"
  may_only_negative:
    message: "“能”只用在“不能”和“什么都不能”里"
    hint: "请说什么事绝不能发生：“什么都不能掉下来。”"
  norm_with_if:
    message: "“不能”说的是绝不能发生的事，不能带“如果”"
    hint: "请单独说（“什么都不能掉下来。”），或者说“如果……，某物不会掉下来”"
  not_a_sort:
    message: "“{word}”不是一种东西"
    hint: "请说它是什么：“吉姆是一个人”"
  noun_as_adjective:
    message: "“{word}”在这里是名词"
    hint: "请说“是一个{noun}”"
  not_adjective_here: "“{word}”在这里不是形容词"
  there_is_no_place:
    message: "“有……”要说在哪里"
    hint: "请说“桌子上有一个罐子”"
  nothing_happens:
    message: "“没有……”或“什么都……”不能当作会发生什么的主语"
    hint: "请说任意一个：“如果……，一个罐子不会掉下来”"

  # --- 名词短语 (grammar/_semantics_nouns.py) ------------------------------------------
  nothing_after_prep: "“什么都没有”不能放在这个位置"
  universal_not_core:
    message: "这里的“{word}”：只有任务所作用的东西或句子所说的东西才能是“每一个”"
    hint: "比如说“把每个杯子都放在桌子上。”或“每个杯子都在桌子上。”"
  universal_counted:
    message: "“{word}”和数量或“另一个”一起用没有意思"
    hint: "要说所有的杯子，请说“每个杯子”"
  any_needs_not:
    message: "“{word}”前面要有否定"
    hint: "请说“……没有{word}……”或者“……有东西……”"
  double_negation:
    message: "否定和“{word}”一起用是双重否定"
    hint: "请去掉否定再说"
  how_many_not_sort: "“多少{words}”：“{words}”不是一种东西"
  count_not_sort:
    message: "“……是{words}”：“{words}”不是能数的一种东西"
    hint: "比如说“厨房里的人有多少是女人”"
  not_a_noun: "“{word}”不是名词"
  count_out_of_range:
    message: "“{number}”：东西的数量必须在1到{most}之间"
    hint: "请一次少说几个东西"
  noun_missing: "这里少了一个名词"
  manner_not_who: "“{phrase}”说的是一个人的样子，不是哪个人：任务在这里要一个人或一个东西；请说“{phrase}的人”"
  phrase_ends_adjective:
    message: "“{word}”是形容词；名词短语要以名词结尾"
    hint: "比如“红色的罐子”、“吉姆”、“客厅”"
  phrase_ends_verb:
    message: "“{word}”是动词；名词短语要以名词结尾"
    hint: "比如“红色的罐子”、“吉姆”、“客厅”"
  phrase_ends_not_noun:
    message: "“{word}”不是名词；名词短语要以名词结尾"
    hint: "比如“红色的罐子”、“吉姆”、“客厅”"
  name_of: "“……的{phrase}”：名字前面不能带“……的”"
  other_unnamed: "“{said}”：这句话前面还没有提到过{phrase}"
  attributive_noun:
    message: "“{word}”是名词，不能用来修饰“{phrase}”"
    hint: "请把“{lemma}{phrase}”作为一个名词加到词典里，或者说“{lemma}里的{phrase}”"
  attributive_not_adjective:
    message: "“{word}”不是形容词，不能用来修饰“{phrase}”"
    hint: "请把“{lemma}{phrase}”作为一个名词加到词典里，或者说“{lemma}里的{phrase}”"

  # --- 代词 (grammar/_semantics_referents.py) ------------------------------------------
  plural_unresolved:
    message: "“{word}”前面要先提到几个东西"
    hint: "请先说出它们，比如“两个罐子”或“书和杯子”"
  pronoun_not_person: "“{word}”指的是一个人，但“{thing}”是一个东西"
  no_antecedent_person:
    message: "这句话里“{word}”前面没有可以指的人"
    hint: "请说出是谁，比如“吉姆”"
  no_antecedent_thing:
    message: "这句话里“{word}”前面没有可以指的东西"
    hint: "请说出是什么东西，比如“书”"

  no_antecedent_left_out:  # 拿给我：省略了“它”
    message: "“{verb}”没有说{verb}什么，这句话前面也没有可以指的东西"
    hint: "请说出是什么东西，比如“把书拿给我。”"
  # --- 任务 (grammar/_semantics_tasks.py) ----------------------------------------------
  whereabouts_modal: "“你{modal}找到……”：请说“你可以在……找到……”"
  back_no_place:
    message: "带回到哪里？没有说过{phrase}在哪里"
    hint: "请说他们在哪里：“在书桌旁边见玛丽，……，然后带领她回去。”"
  back_no_one:
    message: "带回到哪里？没有说过要带回去的人在哪里"
    hint: "请说他们在哪里：“在书桌旁边见玛丽，……，然后带领她回去。”"
  relative_no_np: "“在……的”要修饰一个名词短语"
  coordinate_no_object: "“{verb}”没有宾语可以和这个并列"
  no_frame:
    message: "“{verb}”不能这样用：有{count}个宾语"
    hint: "词典里的用法是：{frames}"  # the frames as rules/lexicon/verbs.yaml writes them
  no_frame_phrases:
    message: "“{verb}”不能这样用：有{count}个宾语，还有 {preps} 短语"
    hint: "词典里的用法是：{frames}"
  kind_mismatch: "“{phrase}”是{what}，但“{verb}”的{role}要{need}"
  # 任务少说了一部分：它需要什么，以及反问
  missing_role:
    message: "“{verb}”需要{needs}：{question}"
    hint: "请在句子里说出来，或者回答这个问题"
  ask_place: "我应该{verb}哪里？"
  ask_place_it: "我应该把{it}{verb}到哪里？"
  ask_recipient_place: "我应该把它{verb}到哪里，或者{verb}给谁？"
  ask_recipient: "我应该把它{verb}给谁？"
  ask_theme: "我应该{verb}什么？"
  ask_role: "{role}是什么？"
  ask_elsewhere: "我应该把{it}{verb}到哪里？{subject}已经在{place}了。"

  # --- 每个／所有 (grammar/_semantics_universal.py) -------------------------------------
  belongs_one_thing:
    message: "“放回原处”前面要有一个东西"
    hint: "请说“把每样东西都放回原处。”或“把杯子放回去。”"
  belongs_pronoun: "“{word}的原处”：请说“它”"
  universal_question:
    message: "问题里的“{word}”：我只回答关于一个东西的问题"
    hint: "请问“杯子在桌子上吗？”或“桌子上有什么？”"
  universal_rule:
    message: "规则里的“{word}”：规则本来就是说每一个的"
    hint: "请说“如果……，一个杯子会掉下来。”"
  universal_there_is:
    message: "“有{word}……”没有意思"
    hint: "请说“每个杯子都在桌子上。”"
  universal_not:
    message: "“{word}……都不……”：是一个都不，还是不是全部？"
    hint: "请说“没有一个杯子在桌子上。”或者说出哪些不是"
  universal_prohibition:
    message: "“不要……{word}……”：是一个都不要，还是不要全部？"
    hint: "请只说一个东西：“不要打开厨房门。”"
  universal_any_time:
    message: "“{verb}{word}……”：“每个都在某个时候{verb}一下”不是一个能计划的目标"
    hint: "请说它们最后应该在哪里：“把每个杯子都放在桌子上。”"
  universal_two:
    message: "一句话里有两个“{word}”：哪个对应哪个？"
    hint: "请把其中一个说成确定的：“把每个杯子都放在盒子里。”"
  universal_companion:
    message: "“{phrase}”和“{said}”：是所有的共用一个，还是每个各一个？"
    hint: "请说清楚是哪个：“……那{phrase}”"

  # --- 问题 (grammar/semantics.py) -----------------------------------------------------
  where_needs_at: "“哪里”需要词典里有介词“at”"
  yesno_needs_what:
    message: "是非问题要说出检查什么"
    hint: "请问“门开着吗？”或“书在桌子上吗？”"
  question_nothing:
    message: "问题不能问“什么都没有”或“没有……”"
    hint: "请问“桌子上有什么？”或“桌子上有东西吗？”"


  # --- 说明书的中文句式 (grammar/zh_actions.py) --------------------------------------
  zh_steps_no_thing:
    message: "“{verb}步骤”没有说对什么做，步骤里也没有把什么东西放到哪里"
    hint: "请说出对什么做：{verb}食物的步骤：……"
  zh_before_action:
    message: "“{word}”不能放在动作前面"
    hint: "请说“一按……，……就……”或“按……，……就……”"
  zh_effect_one_action:
    message: "“，……就会”前面要说一个动作和它作用的一个东西"
    hint: "请说“按开始键，微波炉就会加热。”"
  zh_effect_what_comes:
    message: "动作后面要说会发生什么"
    hint: "请说“……，微波炉就会加热”（或“就会停止加热”）"
  zh_ba_where_unsaid:
    message: "“把……{verb}……”没有说放到哪里"
    hint: "请说“把……{verb}在X上”，或者用说出去向的动词，比如“放进”"
  zh_verb_no_state:
    message: "“{verb}”不是东西可以处于的状态"
    hint: "请用词典里有状态的动词，比如“加热”（heat：heating(Subject)）"
  zh_verb_no_gerund:
    message: "“{verb}”（{english}）在词典里没有 -ing 形式"
    hint: "请在 rules/lexicon/verbs.yaml 里加上“{english}ing: {{same_as: {english}}}”，像 pressing 那样"

  # --- GPSR 的中文句式 (grammar/zh_gpsr.py) -----------------------------------------
  zh_no_day:
    message: "“{word}”不是一天：“……是星期几”和“……是几号”问的是某一天是哪天"
    hint: "请在“是”前面说“今天”或“明天”"
  zh_word_unlisted:
    message: "“{word}”需要中文词典文件里的一个词条（语法里的词代表它）"
    hint: "请把它加到 rules/lexicon/zh/gpsr.yaml 里"
  zh_given_to_alone:
    message: "这里的“给……”前面要有用“和”并列的东西"
    hint: "请说“拿书和杯子给我。”或“把它拿给我。”"

  # --- 中文转换的消息 (grammar/zh_semantics.py, zh_names.py) -------------------------
  zh_no_counterpart: "这种句子还没有对应的英文句子，不能理解"
  zh_is_what_kind: "“是”后面请说是哪一类东西：一个人、一本书"
  zh_ma_question:
    message: "带“吗”的问题问的是东西在哪里或者是什么状态"
    hint: "比如问“书在桌子上吗？”或“门开着吗？”"
  zh_no_ordinal:
    message: "英文词典里没有“第{number}”这个序数词"
    hint: "请把它加到 rules/lexicon/core.yaml 的 ordinals: 下面"
  zh_ordinal_unknown:
    message: "“{said}”不是这个世界里的东西（“{said}”指的是像{ident}这样带编号的东西）"
    hint: "请对有带编号的{head}的世界说（kejia plan --world W），或者只说“{head}”"
  zh_how_many_task:
    message: "问有几个要说成一个任务"
    hint: "请说“告诉我{said}。”"
  zh_place_needs_loc: "“{marker}……”需要一个表示位置的词：“上”或“里”"
  zh_verb_unlisted: "“{word}”作动词需要中文词典文件里 verbs: 下的一个词条"
  zh_numbered_unknown:
    message: "“{said}”不是这个世界里的东西（“{said}”指的是像{ident}这样带编号的东西）"
    hint: "请对有{ident}的世界说（kejia plan --world W），或者只说“{head}”"
  zh_numbered_described:
    message: "“{said}”不是这个世界里的东西（“{said}”指的是像{ident}这样带编号的东西）"
    hint: "带编号的东西只有一个：请只说“{head}{count}”，不要加别的词"
  zh_relative_claim:
    message: "“{said}”用地方来指{thing}：把地方放在“的”前面只能在任务里说，陈述句里不能这样说"
    hint: "请用单独的句子说它在哪里：{thing}在{place}。"
  zh_relative_done:
    message: "“{said}”用对它做过的事来指一个东西：这种说法（英文里也一样）还不能理解"
    hint: "请说它是什么或者在哪里：红色的{thing}、桌子上的{thing}"
  zh_give_noun:
    message: "这里不能用“{noun}”：“给{noun}{thing}”是把{thing}交给一个人，而{noun}不是人"
    hint: "要把它放在那里，请说“把{thing}放在{noun}上。”"
  zh_none_of_kind:
    message: "“没有{said}”说的是某一类东西一个都没有：“没有”后面只说这一类东西"
    hint: "比如“桌子上没有罐子。”或“没有人在厨房里。”"

# 组成消息的固定词语
words:
  needs_place: "一个地方"
  needs_recipient_place: "一个地方或者要交给的人"
  needs_recipient: "要交给的人"
  needs_theme: "一个东西"
  needs_role: "{role}"
  needs_elsewhere: "另一个地方"
  need_object: "一个东西"
  need_person: "一个人"
  need_place: "一个地方"
  need_or: "或"
  role_theme: "对象"
  role_recipient: "接收者"
  role_place: "地点"
  role_source: "来源"
  named_it: "它"
  named_him: "他"
  named_her: "她"
  named_them: "它们"
  subject_it: "它"
  subject_him: "他"
  subject_her: "她"
  subject_them: "它们"
  subject_name: "{name}"
  frames_none: "没有（它不是一个任务）"
  frames_and: "；"
  preps_and: "、"
  # 名词所指的项的种类（kind_mismatch 的 {what}：手势不是一个东西）
  kind_affiliation: "所属单位"
  kind_agent: "机器人"
  kind_country: "国家"
  kind_date: "日期"
  kind_day: "日子"
  kind_gender: "性别"
  kind_gesture: "手势"
  kind_joke: "笑话"
  kind_left: "左边"
  kind_month: "月份"
  kind_name: "名字"
  kind_pose: "姿势"
  kind_question: "问题"
  kind_right: "右边"
  kind_team: "队伍"
  kind_time: "时间"
  kind_today: "今天"
  kind_tomorrow: "明天"
  kind_week: "星期"
