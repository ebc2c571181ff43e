# GPSR command grammar (template language: src/robot_nlu/generator/template.py).
# Slot spans may start with an article; for keyword-style domains the sampler leaves leading
# articles out of the slot, as the annotation conventions say.
domain: gpsr

lexicon:
  # Politeness and framing that belong to the command's phrase.
  ask: ["", "", "", please, could you, could you please, can you, can you please, would you,
        would you please, i need you to, i want you to, i would like you to, you should,
        you must, robot, robot please, will you, "please,", kindly, "now", go and, try to,
        i'd like you to, would you mind to]
  det: [the, the, a, an, some, that, this]
  the: [the]
  go: [go, navigate, move, walk, drive, head, proceed, get, travel, run, come, roll]
  find_v: [find, locate, look for, search for, spot, seek, search, detect,
           identify, recognize]
  grasp_v: [grasp, pick up, take, grab, get, fetch, collect, pick, lift, take hold of, seize]
  place_v: [put, place, leave, set, drop, put down, set down, deposit, lay, position]
  bring_v: [bring, give, deliver, hand, pass, take, carry, fetch, get]
  deliver_v: [deliver, give, hand, pass, bring, take, carry, hand over]
  meet_v: [meet, get to know, introduce yourself to, greet, say hello to, talk to, contact,
           approach, salute]
  guide_v: [guide, escort, lead, accompany, take, conduct, show the way to, walk, bring]
  follow_v: [follow, go after, come behind, track, follow after, stay behind, keep following]
  tell_v: [tell, say, say to, report, inform, let know, explain]
  answer_v: [answer, reply, respond to, solve]
  to_loc: [to, to, into, towards, toward, inside, in]
  at_loc: [at, in, on, near, next to, by, beside, inside]
  on_loc: [on, in, on top of, into, inside, onto, at, over]
  from_loc: [from, off, out of, at, in, on]
  person_word: [person, man, woman, guy, girl, boy, lady, gentleman, child, kid, visitor,
                guest, elderly person, someone, somebody, customer, operator, doctor, waiter]
  person_desc:
    - $person_word
    - $gesture $person_word
    - $person_word $gesture
    - $pose $person_word
    - $person_word $pose
    - $person_word wearing $clothes
    - $person_word with $clothes
  person_any: [$name, $name, $name, $person_desc]
  object_any: [$object, $object, $object, $category_singular, $object, (red|blue|green|yellow|white|black|small|big|empty|full|new|old) $object]
  where: [$room, $place, $placement]
  pron_me: [me, me, us]
  tellable: [$tell]
  question_word: [a question, the question, some questions, a quiz, a riddle, my question, a question of mine]
  wh: [how many, the number of]

commands:
  motion:
    - $ask $go $to_loc the {destination $room}
    - $ask $go $to_loc the {destination $place}
    - $ask $go $at_loc the {destination $placement}
    - $ask $go from the {source $where} $to_loc the {destination $where}
    - $ask $go (back|) (to|) {destination (here|home|there)}
    - $ask (enter|visit|reach|approach|go inside) the {destination $place}
    - $ask (get|come|go) (over|) to the {destination $room} (now|quickly|right now|)
    - $ask $go to the {destination $room} passing by the {source $placement}
    - $ask (exit|leave) the {source $room}
    - $ask (go|move|drive) (through|across) the {source $room} to the {destination $place}
    - $ask return to the {destination $place}
    - $ask $go {destination @place}
  meet:
    - $ask $meet_v {person $person_any}
    - $ask $meet_v {person $name} $at_loc the {destination $where}
    - $ask $meet_v the {person $person_desc} $at_loc the {destination $where}
    - $ask $meet_v {person $name} (who|that) is (waiting|standing|sitting) $at_loc the {destination $where}
    - $ask $meet_v {person $person_any} {destination (there|here)}
    - $ask $meet_v the {person person} {destination @place}
    - $ask (ask|) {person $name} (for|) (their|his|her) name $at_loc the {destination $where}
    - $ask $meet_v {person @person}
  grasp:
    - $ask $grasp_v $det {object $object_any}
    - $ask $grasp_v $det {object $object_any} $from_loc the {source $placement}
    - $ask $grasp_v $det {object $object_any} (that is|which is|lying|standing|) $on_loc the {source $placement}
    - $ask $grasp_v {object @object}
    - $ask $grasp_v {object @object} $from_loc the {source $placement}
    - $ask $grasp_v the (biggest|smallest|heaviest|lightest|largest|thinnest) {object $category_singular} $from_loc the {source $placement}
    - $ask $grasp_v (a|an|one|any) {object $category_singular} $from_loc the {source $where}
    - $ask (pick|lift) the {object $object_any} up
    - $ask $grasp_v {object (it|them)}
  place:
    - $ask $place_v $det {object $object_any} $on_loc the {destination $placement}
    - $ask $place_v {object @object} $on_loc the {destination $placement}
    - $ask $place_v {object @object} (down|) (there|here|)
    - $ask $place_v {object @object} $on_loc the {destination $placement} in the $room
    - $ask $place_v $det {object $object_any} $on_loc the {destination $placement} (please|now|)
    - $ask (store|arrange|stow|keep) the {object $object_any} $on_loc the {destination $placement}
    - $ask $place_v {object @object} {destination (there|here)}
    - $ask (throw|toss) the {object $object_any} (in|into) the {destination $placement}
  take:
    - $ask $bring_v {person $pron_me} $det {object $object_any}
    - $ask $bring_v {person $pron_me} $det {object $object_any} $from_loc the {source $placement}
    - $ask $bring_v $det {object $object_any} to {person $person_any}
    - $ask $deliver_v $det {object $object_any} to {person $name} $at_loc the {destination $where}
    - $ask $deliver_v $det {object $object_any} to the {person $person_desc} $at_loc the {destination $where}
    - $ask $bring_v $det {object $object_any} $from_loc the {source $placement} to the {destination $placement}
    - $ask (take|carry|move|bring|transport) $det {object $object_any} from the {source $where} to the {destination $where}
    - $ask $bring_v $det {object $object_any} to the {destination $where}
    - $ask $bring_v {object @object} to {person $person_any}
    - $ask $bring_v {object @object} to {person $pron_me}
    - $ask $bring_v {person $pron_me} {object @object}
    - $ask $deliver_v {object @object} to {person $name} $at_loc the {destination $where}
    - $ask $deliver_v {object @object} to {person @person}
    - $ask $bring_v {object @object} to the {destination $where}
    - $ask $deliver_v {object @object} to the {person $person_desc} $at_loc the {destination $where}
    - $ask $bring_v {person $name} $det {object $object_any}
    - $ask $bring_v {person $pron_me} $det {object $object_any} (from|in) the {source $room}
    - $ask $bring_v {person $pron_me} (something to drink|something to eat|something) $from_loc the {source $placement}
    - $ask (serve|offer) $det {object $object_any} to {person $person_any}
    - $ask $bring_v {object (it|them)} {destination (here|there)}
  tell:
    - $ask $tell_v {person $pron_me} {what_to_tell $tellable}
    - $ask $tell_v {what_to_tell $tellable} to {person $person_any}
    - $ask $tell_v {what_to_tell $tellable} to {person $name} $at_loc the {destination $where}
    - $ask $tell_v {what_to_tell $tellable} to the {person $person_desc} $at_loc the {destination $where}
    - $ask $tell_v {person $name} {what_to_tell $tellable}
    - $ask $tell_v {person $pron_me} {what_to_tell $wh} {object $category} there are $on_loc the {destination $placement}
    - $ask $tell_v {person $pron_me} {what_to_tell $wh} {object $object} (are|there are|you can see|are there) $on_loc the {destination $where}
    - $ask (count|find out) {what_to_tell how many} {object $category} (are|there are) $on_loc the {destination $placement}
    - $ask $tell_v {person $pron_me} {what_to_tell $wh} {person (people|persons|men|women|children|guests)} (are|there are) $pose in the {destination $room}
    - $ask $tell_v {person $pron_me} the {what_to_tell (name|gesture|pose|shirt colour|age|height)} of the {person $person_desc} $at_loc the {destination $where}
    - $ask $tell_v {person $pron_me} (what|which) is the {what_to_tell (biggest|smallest|heaviest|lightest|largest|thinnest) (object|thing)} $on_loc the {destination $placement}
    - $ask $tell_v {person $pron_me} (what|which) is the {what_to_tell (biggest|smallest|heaviest|lightest)} {object $category_singular} $on_loc the {destination $placement}
    - $ask $tell_v {person @person} {what_to_tell $tellable}
    - $ask $tell_v {what_to_tell $tellable} to the {person person} {destination @place}
    - $ask (introduce yourself|present yourself) to {person $person_any}
    - $ask $tell_v {person $pron_me} {what_to_tell where} the {object $object} is
    - $ask $tell_v {person $pron_me} {what_to_tell (whether|if)} there is $det {object $object_any} $on_loc the {destination $placement}
  answer:
    - $ask $answer_v $question_word
    - $ask $answer_v $question_word (of|from|to) {person $person_any}
    - $ask $answer_v $question_word (of|from|to) {person $name} $at_loc the {destination $where}
    - $ask $answer_v $question_word (of|from|to) the {person $person_desc} $at_loc the {destination $where}
    - $ask $answer_v $question_word to the {person person} {destination @place}
    - $ask $answer_v {person @person} $question_word
    - $ask $answer_v (the|) $question_word of {person @person}
    - $ask (let|allow) {person $person_any} (to|) ask you a question and answer it
  find:
    - $ask $find_v $det {object $object_any}
    - $ask $find_v $det {object $object_any} $at_loc the {destination $where}
    - $ask $find_v {person $name}
    - $ask $find_v {person $name} $at_loc the {destination $where}
    - $ask $find_v $det {person $person_desc} $at_loc the {destination $where}
    - $ask $find_v $det {person $person_desc}
    - $ask $find_v {object @object} $at_loc the {destination $where}
    - $ask $find_v {object @object}
    - $ask $find_v {person @person}
    - $ask (see if|check if|check whether) there is $det {object $object_any} $at_loc the {destination $where}
    - $ask $find_v (a|an|one|any) {object $category_singular} $at_loc the {destination $where}
    - $ask (look|search) for {person $name} in the {destination $room}
    - $ask (look|search) for $det {object $object_any} {destination (there|here)}
    - $ask $find_v the {person person} {destination @place}
  guide:
    - $ask $guide_v {person $person_any} to the {destination $where}
    - $ask $guide_v {person $name} from the {source $where} to the {destination $where}
    - $ask $guide_v the {person $person_desc} from the {source $where} to the {destination $where}
    - $ask $guide_v {person @person} to the {destination $where}
    - $ask $guide_v {person @person} (back|) to {destination (here|there)}
    - $ask $guide_v {person @person} (out|outside)
    - $ask $guide_v {person $person_any} to (the|) {destination (exit|entrance|door|front door)}
    - $ask (help|assist) {person $person_any} to (get|go) to the {destination $where}
    - $ask $guide_v {person @person} from the {source $where} to the {destination $where}
  follow:
    - $ask $follow_v {person $pron_me}
    - $ask $follow_v {person $person_any}
    - $ask $follow_v {person $name} to the {destination $where}
    - $ask $follow_v {person $name} from the {source $where} to the {destination $where}
    - $ask $follow_v {person @person}
    - $ask $follow_v {person @person} to the {destination $where}
    - $ask $follow_v the {person $person_desc} $at_loc the {destination $where}
    - $ask $follow_v {person $pron_me} (around|) (please|now|)
    - $ask (stay with|come with|walk with) {person $pron_me}

# Out-of-domain requests and context statements: action "other", no slots. A slot inside one
# only marks a possible antecedent ("i lost my {object wallet}, find it").
other:
  - $ask (turn|switch) (on|off) the (radio|lights|light|tv|television|heater|fan|oven|music|computer|stove|air conditioning)
  - $ask (open|close|lock|unlock|shut) the (window|windows|curtains|blinds|garage door|fridge door|gate|door)
  - what is the (capital|population|currency|language) of (france|germany|japan|brazil|italy|spain|canada|china|india|portugal)
  - $ask (wash|do|dry|clean) the (dishes|laundry|floor|windows|car|bathroom|clothes)
  - $ask (cook|make|prepare) (dinner|lunch|breakfast|a cake|coffee|pancakes|a sandwich)
  - $ask (sing|play) (a song|some music|the piano|a game|chess|with me|the guitar)
  - $ask (dance|jump|sit down|stand up|lie down|spin around|do a backflip|fly|swim) (for me|now|)
  - $ask (call|phone|text|email) (my mom|the police|a taxi|an ambulance|the doctor|my friend|$name)
  - $ask (order|buy) (a pizza|groceries|some flowers|a ticket|new shoes) (online|for me|)
  - $ask (water|feed) the (plants|flowers|cat|dog|fish|garden)
  - $ask (vacuum|sweep|mop|tidy up|clean) the {destination $room}
  - $ask (charge|recharge|restart|shut down|turn off) (yourself|your battery|the computer|my phone)
  - i (lost|forgot|dropped|misplaced|can't find|broke|left) my {object $object}
  - i (left|put|forgot) my {object $object} (in|on) the $where
  - (i am|i'm) (thirsty|hungry|tired|bored|cold|hot|sleepy|sick|happy|sad|late)
  - (it is|it's) (cold|hot|dark|late|raining|sunny|too loud|noisy) (in here|outside|today|)
  - (my|the) (guests|friends|parents|kids|children|family) (are coming|will arrive|are here|are hungry) (soon|tonight|today|)
  - (there is|there's) (a party|a meeting|a game|a storm) (tonight|today|tomorrow|)
  - (what time is it|how are you|who are you|what is your name|do you like music|are you a robot)
  - (how much|how far|how long|how old) (is the moon|is paris|does it take|is this house|is the sun)
  - $ask (remind me|set an alarm|set a timer|schedule a meeting) (at|for|in) (seven|ten minutes|noon|tomorrow)
  - $ask (check|read) (my email|the news|the weather forecast|my messages|the calendar)
  - $ask (fix|repair|paint|build) (the|a) (chair|table|door|fence|shelf|bike|car)
  - $ask (take|make) a (picture|photo|video|selfie|note) (of me|of us|)
  - (thank you|thanks|good job|well done|hello|hi robot|good morning|good night|goodbye|never mind|forget it|stop)
  - $ask (iron|fold|sew) (the|my) (shirt|clothes|pants|towels)
  - the {object $object} is (broken|empty|dirty|missing|on the floor|gone|expensive)
  - (we|i) (need|want|ran out of) (more|some|) {object $object}

# How commands of one instruction are joined; connectives belong to no command.
connectives: [and, and, and then, then, ",", ", then", ", and", after that, afterwards, next,
              ", and then", and after that, "", "", also, ", next", once done, finally]
# Said before the first command; they belong to no command either.
prefixes: [hey robot, robot, please, um, uh, okay robot, excuse me, hi, hello robot, listen,
           so, well, ok, hey, "robot,"]
# Said between commands by hesitant speakers.
fillers: [um, uh, er, hmm, please]
