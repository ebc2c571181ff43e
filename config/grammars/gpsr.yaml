# GPSR command grammar (template language: src/robot_nlu/data/generator/template.py).
# Slot spans may start with an article; for keyword-style domains the sampler leaves leading
# articles out of the slot, as the annotation conventions (docs/annotation.md) say.
# Possessives ("my", "anna's", "the guest's") stay outside the slot; a corrected-away word
# ("the kitchen, no, the bedroom") is written as a list outside braces.
domain: gpsr

# Shared word lists (config/lexicons/*.yaml): $any_name, $any_name_possessive, $any_object,
# $any_place, none of them in the default arena, so held-out arena words stay unseen.
lexicon_files: [people, things]

lexicon:
  # Politeness and framing that belong to the command's phrase.
  # Most commands start with their verb; a boundary between two commands said without a
  # connective is then at a bare verb, as people say them ("go to the kitchen find the milk").
  ask: ["", "", "", "", "", "", $polite, $polite, $polite]
  polite: [please, could you, could you please, can you, can you please, would you,
           would you please, i need you to, i want you to, i would like you to, you should,
           you must, robot, robot please, will you, "please,", kindly, "now", go and, try to,
           i'd like you to, would you mind to, could you maybe, do me a favor and, "okay,",
           "hey,", be so kind and, can you go and, i'd love for you to, "alright,", just,
           "so,", "robot,", would you be so kind as to, if you could, "please, robot,"]
  # Hesitations and fillers said inside a command (mostly nothing).
  hes: ["", "", "", "", "", "", "", "", um, uh, "um,", "uh,", er, like, you know, hmm, "well,",
        "let me see,"]
  hes_mid: [um, uh, er, "um,", "uh,", hmm, like, you know, "what's it called,", "let me think,",
            "uh, you know,"]
  # A speaker correcting themselves: what stands before it is no slot.
  correction: ["no,", "no, sorry,", "sorry,", i mean, "sorry, i mean", "no wait,", "actually,",
               "oops,", "no no,", "wait, no,", "uh, no,", "or rather", "make that"]
  det: [the, the, a, an, some, that, this]
  the: [the]
  owner: [my, my, my, your, his, her, their, our, the guest's, the host's, the kid's, my mom's,
          my dad's, grandma's, grandpa's, the baby's, my friend's, the doctor's, $any_name_possessive,
          $any_name_possessive]
  # ---- verbs -------------------------------------------------------------------------
  go: [go, navigate, move, walk, drive, head, proceed, get, travel, run, come, roll]
  go_to: [$go $to_loc, $go $to_loc, $go $to_loc, head over to, swing by, pop over to,
          make your way to, get yourself to, hurry to, rush to, go over to, come over to,
          go back to, move over to, head off to, wander over to, go on over to, get over to,
          drive over to, go straight to, head straight to, scoot over to]
  # "find" itself most often: a phrase that begins with it is how people chain "go to the
  # kitchen find the milk", and the splitter must see it begin phrases.
  find_v: [find, find, find, find, locate, look for, search for, spot, seek, search, detect,
           identify, recognize, look around for, hunt for, track down, try to find,
           search around for, hunt down, go find, look out for, go look for, scout for]
  # Fetch / get / retrieve without a recipient is taking (annotation.md, item 9).
  grasp_v: [grasp, pick up, take, grab, collect, pick, lift, take hold of, seize,
            snag, grab hold of, pick out, get hold of]
  place_v: [put, place, leave, set, drop, put down, set down, deposit, lay, position, stick,
            pop, drop off, put back, stash, release]
  # Verbs before a recipient: "bring me X", "grab her a coke".
  bring_v: [bring, give, deliver, hand, pass, take, fetch, get, grab, snag, bring back]
  # Verbs before "X to a place".
  carry_v: [bring, take, carry, deliver, move, transport, get, bring back, take back, haul, bring over]
  deliver_v: [deliver, give, hand, pass, bring, take, carry, hand over, pass on, bring over,
              fetch, get]
  # Verbs before "X for me".
  fetch_v: [fetch, get, grab, bring, snag, retrieve, pick up, collect]
  meet_v: [meet, get to know, introduce yourself to, greet, say hello to, talk to, contact,
           approach, salute, say hi to, wave to, welcome, shake hands with, go and greet,
           present yourself to, wave at, go and say hello to]
  guide_v: [guide, escort, lead, accompany, take, conduct, show the way to, walk, bring, usher,
            see]
  follow_v: [follow, go after, come behind, track, follow after, stay behind, keep following,
             tail, trail, shadow, walk behind, stick with, keep up with, stay close to,
             go behind, come after, stay on the heels of]
  # "tell P X" and "tell X to P"
  tell_v: [tell, tell, tell, say to, report to, explain to]
  tell_to_v: [tell, say, report, explain, repeat, mention, communicate]
  # where something is (no motion into it)
  on_at: [on, in, inside, on top of, at, under]
  answer_v: [answer, answer, respond to, solve, reply to]
  search_v: [search, check, scan, look around, look through, comb, explore, sweep, go through,
             inspect]
  look_v: [look, search, check, have a look, take a look, look around, hunt, go look]
  wish: [i'd like, i would like, i want, i need, i would love, i'd love, i could use,
         can i have, could i have, could i get, can i get, may i have, i could really use,
         i'm dying for, i really need, i'd really like, i wish i had, i'd kill for]
  # Between an object and where it lies; no part of either slot ("the cup lying on the table").
  lying: [that is, which is, lying, standing, sitting, resting, "that's", kept, left, placed]
  # ---- prepositions ------------------------------------------------------------------
  to_loc: [to, to, into, towards, toward, inside, in]
  at_loc: [at, in, on, near, next to, by, beside, inside]
  on_loc: [on, in, on top of, into, inside, onto, at, over]
  from_loc: [from, off, out of, at, in, on]
  rel: [next to, beside, near, behind, in front of, left of, right of, to the left of,
        to the right of, on top of, under, close to, underneath, on the left of, on the right of,
        between the $obj_name and]
  # Beside a place without lying on it: the object's description, not its source (annotation.md).
  rel_beside: [next to, beside, near, behind, in front of, left of, right of, to the left of,
               to the right of, close to, on the left of, on the right of]
  # ---- people ------------------------------------------------------------------------
  person_name: [$name, $name, $any_name]
  person_word: [person, person, man, woman, guy, girl, boy, lady, gentleman, child, kid, visitor,
                guest, elderly person, customer, operator, doctor, waiter, old man, old lady,
                young man, young woman, teenager, student, neighbour]
  colour: [red, blue, green, yellow, white, black, grey, orange, purple, pink, brown, striped]
  garment: [shirt, t shirt, dress, jacket, sweater, hoodie, coat, hat, cap, skirt, scarf, jumper]
  people_pl: [people, persons, guests, men, women, children, kids, visitors]
  gesture_adj: [waving, pointing, clapping, nodding, calling, drinking, eating, reading,
                smiling, dancing, talking]
  pose_adj: [sitting, standing, lying, kneeling, seated, crouching]
  hand_up: [with (their|his|her) (left|right) (hand|arm) (up|raised), with (their|his|her) (hands|arms) (up|raised),
            raising (their|his|her) (left|right|) (hand|arm)]
  # A person described by gestures, poses or clothes, without an article.
  person_desc:
    - $person_word
    - $person_word
    - $gesture_adj $person_word
    - $pose_adj $person_word
    - $person_word $gesture
    - $person_word $pose
    - $person_word (who is|that is) $gesture
    - $person_word (who is|that is) $pose
    - $person_word wearing $clothes
    - $person_word (who is|that is) wearing $clothes
    - $person_word with $clothes
    - $person_word in $clothes
    - $person_word (in|wearing|with) (a|the) $colour $garment
    - $colour $garment $person_word
    - $person_word $hand_up
    - $pose_adj $person_word wearing $clothes
  # The same, as said with its article ("the man in the red shirt", "whoever is waving").
  person_np:
    - the $person_desc
    - the $person_desc
    - the $person_desc
    - whoever is $gesture
    - whoever is $pose
    - whoever is wearing $clothes
    - (someone|somebody|anyone) (who is|) $gesture
    - (anyone|anybody|someone) wearing $clothes
  person_any: [$person_name, $person_name, $person_name, $person_np]
  pron_me: [me, me, me, us]
  # ---- objects -----------------------------------------------------------------------
  obj_name: [$object, $object, $any_object]
  adj: [red, blue, green, yellow, white, black, small, big, empty, full, new, old, little,
        large, clean, dirty, plastic, metal, wooden, glass, pink, purple, brown, grey]
  object_any: [$obj_name, $obj_name, $obj_name, $category_singular, $obj_name, $adj $obj_name, $portion]
  thing: [thing, object, item]
  superl: [biggest, smallest, heaviest, lightest, largest, thinnest, tallest, shortest,
           longest, widest]
  # An object told apart by another one: one span ("thing next to the pear").
  object_rel:
    - $thing $rel the $obj_name
    - $thing $rel the $obj_name
    - $obj_name $rel the $obj_name
    - $adj $thing $rel the $obj_name
    - $category_singular $rel the $obj_name
    - $thing $rel_beside the $location
  # A selection kept in the object ("heaviest object", "smallest drink").
  object_sel: [$superl $thing, $superl $category_singular, $superl $obj_name]
  plural_thing: [$category, $category, $category, chairs, cups, bottles, books, plates, apples,
                 cans, boxes, pillows, glasses, shoes, bowls, spoons, toys, items, objects,
                 things, pens, bananas, mugs, forks, knives, lamps, plants, cushions, towels,
                 red objects, empty bottles, dirty dishes]
  # ---- places ------------------------------------------------------------------------
  where: [$room, $place, $placement, $placement, $any_place]
  furniture: [$placement, $placement, $placement, $any_place]
  room_any: [$room, $room, $room, $any_place]
  # ---- tell / answer -----------------------------------------------------------------
  tellable: [$tell]
  question_word: [a question, the question, some questions, a quiz, a riddle, my question,
                  a question of mine, a few questions, their question, the quiz]
  wh: [how many, the number of]
  # A plain question (no "tell me": person=me only when said).
  qask: ["", "", "", "", "", "robot,", "hey,", do you know, "quick question,", i wonder,
         any idea, "hey robot,", "so,", "okay,", "excuse me,"]
  prop: [name, gesture, pose, age, height, shirt colour, shirt color, favourite drink,
         favorite drink, hair colour, jacket colour]
  state: [$gesture, $pose]
  # ---- people's own words (docs/annotation.md, "People's own words") ---------------------
  # A quantity is part of the object, like an adjective ("two clean glasses").
  qty: [two, three, four, five, a few, a couple of, several, both, all the, two of the, three of the]
  qty_num: [two, three, four, five]
  plural_any: [$plural_thing, $category, $adj $plural_thing, $adj $category]
  object_qty: [$qty $plural_any, $qty_num $plural_any, $qty_num $adj $plural_thing]
  # A relative position is a superlative ("the left most cup").
  pos_superl: [left most, leftmost, right most, rightmost, nearest, closest, furthest, farthest,
               front most, back most]
  superl_any: [$superl, $superl, $superl, $pos_superl]
  # Asking for a property of a selected thing: "name of the biggest ..." is what is told.
  prop_obj: [name, colour, color, brand, size, weight, shape, type]
  # Another object as the relation's landmark keeps the phrase in the object, whatever its
  # preposition ("the plate under the napkin"); only an arena place makes it the command's place.
  on_rel: [on, in, under, inside, on top of, underneath, at, beneath, behind, next to]
  side_rel: [on the right side of, on the left side of, at the back of, in front of,
             on the far side of, right next to, just behind, to the left of, to the right of]
  object_rel_any:
    - $thing $side_rel the ($obj_name|$placement|$any_place)
    - $obj_name $side_rel the ($obj_name|$placement|$any_place)
    - $obj_name (that's|that is|which is|lying|sitting) $on_rel the $obj_name
    - $adj $obj_name (on|under|in|behind|beside) the $obj_name
    - $thing (left|right) of the $obj_name
    - $category_singular (that is|that's|) $on_rel the $obj_name
  # What the robot says as a clause ("tell nina what time it is").
  clause_q: [what time it is, what day it is, what day of the week it is, what the date is,
             "what today's date is", what date it is, what the weather is like, what the weather is,
             what the temperature is, how warm it is, what your name is, who you are,
             what your team is called, where your team is from, what the time is, what day today is]
  # A message passed on ("let the cook know that the guests have arrived").
  message:
    - the guests have arrived
    - dinner is ready
    - (lunch|breakfast|dinner) is (served|ready|on the table)
    - the (pizza|food|taxi|package|delivery|mail) (is here|has arrived|is waiting outside)
    - $person_name is (here|waiting|on the way|at the door|running late)
    - (i'll|i will|we'll) be (late|back soon|home in ten minutes|there in a minute)
    - the (meeting|movie|game|party) (starts|is starting|begins) (soon|in five minutes|now|at noon)
    - (we are|we're) out of $obj_name
    - the $obj_name is (on|in) the $placement
    - (it's|it is) time to (go|eat|leave|wake up|get ready)
    - "(i'd|i would) like to see (them|him|her|you) (now|later|in the $room)"
    - (someone|somebody) is at the door
    - the $room is (ready|clean|free now)
  # A person described, a place inside the description ("person in the kitchen raising their left arm").
  person_fronted:
    - $person_word (in|at|near|by|next to) the $where ($gesture|$pose|wearing $clothes|with the $colour $garment|$hand_up)
    - $person_desc (in|at|near|by) the $where
    - $person_desc (sitting on|standing next to|leaning on) the $furniture
    - $person_word (in|at|by) the $room (with|wearing) (the|a) $colour $garment
    - $person_word who is $gesture (in|at) the $where
    - $person_desc
  tell_person: [$person_any, $pron_me, $person_name, the $person_word]
  # Saying what one wants but not with a command verb; a statement before the command.
  has_question: [has a question, has got a question, "has a question for you", "has some questions",
                 has got a few questions, wants to ask you something, needs your help with a question,
                 "has a quick question", wants to know something]
  go_answer: [go answer, go and answer, please answer, "can you answer", could you answer,
              answer, "would you answer", "can you go and answer", "would you mind answering"]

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
    # more verbs and word orders
    - $ask $go_to the {destination $where} (please|now|quickly|real quick|for a second|)
    - $ask $go_to the {destination $room_any}
    - $ask $go_to the {destination $furniture} in the $room
    - $ask $go_to the $hes {destination $where}
    - $ask (enter|visit|reach|check out|go into|step into) the {destination $room_any}
    - $ask from the {source $where}, $go_to the {destination $where}
    - $ask $go_to the {destination $where} from the {source $where}
    - $ask (go|head|move) (over|) {destination (there|here)}
    - $ask (come|get) (back|) over {destination here} (please|now|)
    - $ask $go_to the {destination $where} (through|via|by way of) the {source $room}
    - (your next stop is|i need you in|i need you at|please be at|you should be in) the {destination $where} (now|soon|in five minutes|)
    # self-corrections: the corrected-away place is no slot
    - $ask $go_to the $room, $correction the {destination $room}
    - $ask $go_to the $where, $correction (to|) the {destination $where}
    - $ask $go_to the $hes_mid the {destination $room_any}
    - $ask (go|head|come|get|move) (back|over|) {destination @place} (again|once more|too|as well|)
    # going back: "home", "here" and "there" in several word orders
    - $ask (come|get|go|head|run|hurry|drive|walk|roll|return) (back|straight|right|) {destination home} (now|please|quickly|for now|)
    - $ask (return|go back|come back|head back|get back|move back) to the {destination $where} (now|please|)
    - $ask (return|go back|come back|head back) {destination (home|here|there)} (when you are done|now|please|)
  meet:
    - $ask $meet_v {person $person_any}
    - $ask $meet_v {person $person_name} $at_loc the {destination $where}
    - $ask $meet_v the {person $person_desc} $at_loc the {destination $where}
    - $ask $meet_v {person $person_name} (who|that) is (waiting|standing|sitting) $at_loc the {destination $where}
    - $ask $meet_v {person $person_any} {destination (there|here)}
    - $ask $meet_v the {person person} {destination @place}
    - $ask ask {person $person_name} (for|) (their|his|her) name $at_loc the {destination $where}
    - $ask $meet_v {person @person}
    # more verbs, described people, fronted places
    - $ask $meet_v {person $person_np} $at_loc the {destination $where}
    - $ask $meet_v {person $person_np}
    - $ask (introduce yourself|present yourself|say who you are) to {person $person_any}
    - $ask (introduce yourself|present yourself|say who you are) to {person $person_any} $at_loc the {destination $where}
    - (in|at) the {destination $room_any}, $ask $meet_v {person $person_any}
    - $ask $meet_v {person $person_name}, (who is|they are|who's waiting) (in|at) the {destination $where}
    - $ask ask {person $person_np} (for|) (their|his|her) name
    - $ask ask {person $person_any} what (their|his|her) name is
    - $ask (go|) ask {person $person_np} $at_loc the {destination $where} (for|) (their|his|her) name
    - $ask $meet_v (our|my|the) (new|) (guest|visitor|neighbour|friend) {person $person_name} $at_loc the {destination $where}
    - $ask $meet_v $person_name, $correction {person $person_name}
    - $ask $meet_v {person @person} $at_loc the {destination $where}
    - $ask $meet_v {person @person} {destination @place}
    - $ask (say hello|say hi|wave) to {person @person} (again|too|as well|)
    # going to a named person is meeting them (not motion)
    - $ask $go_to {person $person_name} (at|in|by|near|on|next to) the {destination $where}
    - $ask $go_to {person $person_name} (please|now|real quick|)
    - $ask (go|walk|head|come) (over|up|) to {person $person_name} (who is|who's|) (at|in|by|near) the {destination $where}
    - $ask (go see|go and see|visit|pay a visit to|drop by) {person $person_name} (in|at) the {destination $room_any}
    - $ask $hes (go|head) (over|) to {person @person} (at|in) the {destination $where}
    # a fronted description taken up again by a pronoun, which is in no slot
    - the {person $person_fronted} (,|) $hes $ask (greet|meet|say hello to|introduce yourself to|welcome) (them|him|her)
  grasp:
    - $ask $grasp_v $det {object $object_any}
    - $ask $grasp_v $det {object $object_any} $from_loc the {source $placement}
    - $ask $grasp_v $det {object $object_any} (that is|which is|lying|standing|) $on_at the {source $placement}
    - $ask $grasp_v $owner {object $object_any} $lying $on_at the {source $furniture}
    - $ask $grasp_v the {object $object_sel} $lying $on_at the {source $furniture}
    - $ask $grasp_v {object @object}
    - $ask $grasp_v {object @object} $from_loc the {source $placement}
    - $ask $grasp_v the {object $superl $category_singular} $from_loc the {source $placement}
    - $ask $grasp_v (a|an|one|any) {object $category_singular} $from_loc the {source $where}
    - $ask (pick|lift) the {object $object_any} up
    - $ask $grasp_v {object (it|them)}
    # more verbs, selections, related objects, possessives
    - $ask $grasp_v the {object $object_sel} $from_loc the {source $furniture}
    - $ask $grasp_v the {object $object_sel} (on|in|at) the {source $furniture}
    - $ask $grasp_v the {object $object_rel}
    - $ask $grasp_v the {object $object_rel} $on_loc the {source $furniture}
    - $ask $grasp_v the {object $object_rel} $from_loc the {source $furniture}
    - $ask $grasp_v $owner {object $object_any}
    - $ask $grasp_v $owner {object $object_any} $from_loc the {source $furniture}
    - $ask $grasp_v $det {object $object_any} $from_loc the {source $furniture} (in|of) the $room
    - $ask (take|grab|lift) $owner {object $object_any} (off|out of|from) the {source $furniture}
    # fronted places
    - $from_loc the {source $furniture}, $ask $grasp_v $det {object $object_any}
    - (on|in|at) the {source $furniture}, $ask $grasp_v the {object $object_rel}
    # fillers and self-corrections
    - $ask $grasp_v the $hes_mid the {object $object_any}
    - $ask $grasp_v the $obj_name, $correction the {object $object_any}
    - $ask $grasp_v the {object $object_any} from the $furniture, $correction (from|) the {source $furniture}
    - $ask $hes $grasp_v $det {object $object_any} $hes $from_loc the {source $furniture}
    - $ask $grasp_v {object @object} (from|) {source @place}
    # quantities, relations to other objects, relative superlatives
    - $ask $grasp_v {object $object_qty} $from_loc the {source $furniture}
    - $ask $grasp_v {object $object_qty} (please|now|for me|)
    - $ask $grasp_v the {object $object_rel_any}
    - $ask $hes $grasp_v the {object $object_rel_any} (please|now|)
    - $ask $grasp_v the {object $pos_superl ($obj_name|$thing|$category_singular)} $on_at the {source $furniture}
    - the {object ($object_rel_any|$obj_name (on|in|at) the $furniture|$adj $obj_name)} (,|) $hes $ask (pick up|grab|grasp|take) (it|that|that one)
    - $ask (remove|take away) $det {object $object_any} (please|now|)
    - $ask (remove|take away|take) $det {object $object_any} (off|from) the {source $furniture}
  place:
    - $ask $place_v $det {object $object_any} $on_loc the {destination $placement}
    - $ask $place_v {object @object} $on_loc the {destination $placement}
    - $ask $place_v {object @object} down (please|now|)
    # letting go where the robot stands: no destination said
    - $ask (put down|set down|release|drop|let go of|lay down) $det {object $object_any} (please|now|)
    - $ask $place_v {object @object} $on_loc the {destination $placement} in the $room
    - $ask $place_v $det {object $object_any} $on_loc the {destination $placement} (please|now|)
    - $ask (store|arrange|stow|keep) the {object $object_any} $on_loc the {destination $placement}
    - $ask $place_v {object @object} {destination (there|here)}
    - $ask (throw|toss) the {object $object_any} (in|into) the {destination $placement}
    # more verbs, possessives, related objects
    - $ask $place_v $owner {object $object_any} $on_loc the {destination $furniture}
    - $ask $place_v the {object $object_rel} $on_loc the {destination $furniture}
    - $ask $place_v the {object $object_sel} $on_loc the {destination $furniture}
    - $ask (set|put|lay) $det {object $object_any} down (on|in|at) the {destination $furniture}
    - $ask (set|put|lay|place) $owner {object $object_any} down (on|in|at|onto) the {destination $furniture} (please|now|)
    - $ask (set|put|lay) the {object $object_sel} down (on|in|at) the {destination $furniture}
    - $ask (put|set|lay) {object @object} down (on|in|at) the {destination $furniture}
    - $ask (return|put back) the {object $object_any} (to|on|in) the {destination $furniture}
    - $ask (put away|tidy away|clear away|stash away) the {object $object_any} (in|on|into) the {destination $furniture}
    - $ask (hang|drape) $det {object $object_any} (on|over) the {destination $furniture}
    - $ask (hang up|drape|hang) $owner {object $object_any} (on|over|onto) the {destination $furniture} (please|now|)
    - $ask $place_v {object @object} (back|) (on|in|into|onto) the {destination $furniture}
    - $ask $place_v {object @object} (right|) (next to|beside|near) the {destination $furniture}
    - $ask $place_v {object @object} on the $furniture, $correction (on|in) the {destination $furniture}
    - $ask $place_v the $hes_mid {object $object_any} $on_loc the {destination $furniture}
    - $ask $place_v the $obj_name, $correction the {object $object_any}, $on_loc the {destination $furniture}
    - (on|in) the {destination $furniture}, $ask $place_v $det {object $object_any}
    - $ask $place_v $det {object $object_any} $on_loc the {destination $furniture} (in|of) the $room
    - $ask $place_v {object @object} {destination @place}
    - $ask $place_v {object $object_qty} $on_loc the {destination $furniture}
    - $ask $place_v the {object $object_rel_any} $on_loc the {destination $furniture}
    # furniture in a room: the furniture is the place, the room is context
    - $ask $place_v {object (it|them)} (on|in|onto|into|inside) the {destination $furniture} (in|of) the $room
    - $ask (leave|put|set|stick) $det {object $object_any} (on|in|by) the {destination $furniture} (over|) (in|of) the $room
  take:
    - $ask $bring_v {person $pron_me} $det {object $object_any}
    - $ask $bring_v {person $pron_me} $det {object $object_any} $from_loc the {source $placement}
    - $ask $deliver_v $det {object $object_any} to {person $person_any}
    - $ask $deliver_v $det {object $object_any} to {person $person_name} $at_loc the {destination $where}
    - $ask $deliver_v $det {object $object_any} to the {person $person_desc} $at_loc the {destination $where}
    - $ask $carry_v $det {object $object_any} $from_loc the {source $placement} to the {destination $placement}
    - $ask (take|carry|move|bring|transport) $det {object $object_any} from the {source $where} to the {destination $where}
    - $ask $carry_v $det {object $object_any} to the {destination $where}
    - $ask $deliver_v {object @object} to {person $person_any}
    - $ask $deliver_v {object @object} to {person $pron_me}
    - $ask $bring_v {person $pron_me} {object @object}
    - $ask $deliver_v {object @object} to {person $person_name} $at_loc the {destination $where}
    - $ask $deliver_v {object @object} to {person @person}
    - $ask $carry_v {object @object} to the {destination $where}
    - $ask $deliver_v {object @object} to the {person $person_desc} $at_loc the {destination $where}
    - $ask $bring_v {person $person_name} $det {object $object_any}
    - $ask $bring_v {person $pron_me} $det {object $object_any} (from|in) the {source $room}
    - $ask $bring_v {person $pron_me} {object (something to drink|something to eat|something)} $from_loc the {source $placement}
    - $ask (serve|offer) $det {object $object_any} to {person $person_any}
    - $ask $carry_v {object (it|them)} {destination (here|there)}
    # wishes (~): no "me" said, no person slot; context (other) when a later command refers
    # back to what they name ("i need my wallet, bring it to me")
    - ~ $hes $wish (a|some|the|another|) {object $object_any} (please|now|right now|)
    - ~ $wish (a|some|the|) {object $object_any} $from_loc the {source $furniture}
    - ~ $wish (the|my|) {object $object_any} (that is|which is|) (on|in|inside|on top of) the {source $furniture}
    - ~ $wish (a|some|the|) {object $object_any} (in|at) the {destination $room}
    - ~ $wish my {object $object_any}
    - ~ $hes $wish (a|some|another|one more) {object ($adj $obj_name|$category_singular|$obj_name)} (if you can|if possible|when you have a moment|)
    - ~ (please|so|well|) $wish (the|my|our) {object $object_sel}
    - (i want|i need|i'd like|i would like) you to $bring_v {person $pron_me} $det {object $object_any}
    - (i want|i need|i'd like|i would like) (the|a|an|some|) {object $object_any} (brought|delivered|taken) to the {destination $where}
    # selections, related objects, possessives
    - $ask $bring_v {person $pron_me} the {object $object_sel} $from_loc the {source $furniture}
    - $ask $bring_v {person $pron_me} the {object $object_rel}
    - $ask $bring_v {person $pron_me} the {object $object_rel} $from_loc the {source $furniture}
    - $ask $bring_v {person $pron_me} $owner {object $object_any}
    - $ask $deliver_v $owner {object $object_any} to {person $person_any}
    - $ask $bring_v {person $person_name} $owner {object $object_any} $from_loc the {source $furniture}
    - $ask $fetch_v $det {object $object_any} for {person $pron_me}
    - $ask $fetch_v the {object $object_rel} for {person $person_any}
    - $ask $fetch_v $det {object $object_any} $from_loc the {source $furniture} for {person $pron_me}
    - $ask $fetch_v $owner {object $object_any} (off|out of|from) the {source $furniture} for {person $person_any}
    - $ask $fetch_v $det {object $object_any} $lying $on_at the {source $furniture} for {person $pron_me} (please|now|)
    - $ask $bring_v {person $pron_me} $det {object $object_any} $lying $on_at the {source $furniture}
    - $ask $deliver_v $det {object $object_any} $lying $on_at the {source $furniture} to {person $person_any}
    - $ask $carry_v $det {object $object_any} (over|back|) {destination here}
    - $ask $deliver_v $det {object $object_any} to {person $person_np} $at_loc the {destination $where}
    - $ask $deliver_v $det {object $object_any} to {person $person_np}
    - $ask $bring_v {person $person_any} $det {object $object_any} $from_loc the {source $furniture}
    - $ask $deliver_v $det {object $object_any} from the {source $furniture} to {person $person_any}
    - $ask $carry_v $det {object $object_any} $from_loc the {source $furniture} (in|of) the $room to the {destination $where}
    - $ask $bring_v {person $pron_me} $owner {object $object_any} $from_loc the {source $furniture} (in|of) the $room
    # fronted places
    - $from_loc the {source $furniture}, $ask $bring_v {person $pron_me} $det {object $object_any}
    - $from_loc the {source $furniture}, $ask $deliver_v $det {object $object_any} to {person $person_any}
    - (in|at) the {destination $room_any}, $ask $deliver_v $det {object $object_any} to {person $person_any}
    # people in context
    - $ask $bring_v {person @person} $det {object $object_any}
    - $ask $bring_v {person @person} $det {object $object_any} $from_loc the {source $furniture}
    - $ask $deliver_v $det {object $object_any} to {person @person}
    - $ask $bring_v {person @person} {object @object}
    - $ask $deliver_v {object @object} to {person @person} {destination @place}
    # fillers and self-corrections
    - $ask $bring_v {person $pron_me} the $hes_mid the {object $object_any}
    - $ask $bring_v {person $pron_me} the $obj_name, $correction the {object $object_any}
    - $ask $bring_v {person $pron_me} $hes $det {object $object_any} $hes $from_loc the {source $furniture}
    - $ask $deliver_v $det {object $object_any} to $person_name, $correction to {person $person_name}
    - $ask $carry_v {object @object} to the $where, $correction to the {destination $where}
    # fetch / get / move X (from L) with no recipient: the robot is to bring it; a fetch (^)
    # that a later command delivers is a grasp (delivered, below)
    - ^ $ask (fetch|get|retrieve|go get|go fetch|go and get|bring) $det {object $object_any} (please|now|for a sec|)
    - ^ $ask (fetch|get|retrieve|go get|go fetch) $owner {object $object_any} (please|now|)
    - ^ $ask (fetch|get|retrieve|go get|grab and bring) $det {object $object_any} (from|out of|off) the {source $furniture}
    - ^ $ask (get|fetch) $owner {object $object_any} (out of|from|off) the {source $furniture} (please|)
    - $ask (move|shift|relocate) $det {object $object_any} from the {source $furniture} (to|onto|into) the {destination $furniture}
    - $ask (move|carry|get) $owner {object $object_any} (over|) to the {destination $where}
    # quantities, superlatives and relations kept in the object
    - $ask $bring_v {person $pron_me} {object $object_qty} $from_loc the {source $furniture}
    - $ask $bring_v {person $pron_me} {object $object_qty} (please|now|)
    - $ask (fetch|get|grab|snag) {object $object_qty} for {person $person_any}
    - $ask $deliver_v {object $object_qty} to {person $person_any} $at_loc the {destination $where}
    - ^ $ask (fetch|get|retrieve) {object $object_qty} (from|out of) the {source $furniture}
    - $ask $bring_v {person $pron_me} the {object $object_rel_any}
    - $ask $bring_v {person $pron_me} the {object $obj_name} (that's|that is|which is) (in|on|at|inside) the {source $furniture}
    - $ask $bring_v {person $pron_me} the {object $pos_superl ($obj_name|$thing)} $on_at the {source $furniture}
    # furniture in a room: the room is in no slot
    - $ask $carry_v {object @object} (over|) to the {destination $furniture} (in|of) the $room
    # a fronted description of the recipient, taken up by a pronoun in no slot
    - the {person $person_fronted} (,|) $hes $ask (give|hand|bring|pass|take) (them|him|her) $det {object $object_any}
    - the {person $person_fronted} (,|) $hes $ask $deliver_v $det {object $object_any} to (them|him|her)
    - $hes (that|the) {person $person_fronted} (over there|) (,|) $ask (bring|get|fetch) (them|him|her) (a|an|some|the) {object $object_any} (please|)
    # a fronted object, taken up by a pronoun in no slot
    - the {object ($object_rel_any|$obj_name (on|in|at) the $furniture|$pos_superl $obj_name|$superl $thing)} (,|) $hes $ask (bring|give|hand|pass) (it|that|that one) to {person $person_any}
    - the {object ($obj_name next to the $obj_name|$adj $obj_name (on|in) the $furniture)} (,|) $ask (bring|get|fetch) {person $pron_me} (it|that one)
  tell:
    - $ask $tell_v {person $pron_me} {what_to_tell $tellable}
    - $ask $tell_to_v {what_to_tell $tellable} to {person $person_any}
    - $ask $tell_to_v {what_to_tell $tellable} to {person $person_name} $at_loc the {destination $where}
    - $ask $tell_to_v {what_to_tell $tellable} to the {person $person_desc} $at_loc the {destination $where}
    - $ask $tell_v {person $person_name} {what_to_tell $tellable}
    - $ask $tell_v {person $pron_me} {what_to_tell $wh} {object $category} there are $on_at the {destination $placement}
    - $ask $tell_v {person $pron_me} {what_to_tell $wh} {object $plural_thing} (are|there are|you can see|are there) $on_at the {destination $where}
    - $ask (count|find out) {what_to_tell how many} {object $plural_thing} (are|there are) $on_at the {destination $placement}
    # the counted people take the description that follows "are" as the object (annotation.md)
    - $ask $tell_v {person $pron_me} {what_to_tell how many $people_pl} (are|there are) {object $state} in the {destination $room}
    - $ask $tell_v {person $pron_me} the {what_to_tell $prop of the $person_desc} $at_loc the {destination $where}
    - $ask $tell_v {person $pron_me} (what|which) is the {what_to_tell $superl} {object $thing} $on_at the {destination $furniture}
    - $ask $tell_v {person $pron_me} (what|which) is the {what_to_tell $superl} {object $category_singular} $on_at the {destination $furniture}
    - $ask $tell_v {person @person} {what_to_tell $tellable}
    - $ask $tell_to_v {what_to_tell $tellable} to the {person person} {destination @place}
    - $ask $tell_v {person $pron_me} {what_to_tell where} the {object $object_any} is
    - $ask $tell_v {person $pron_me} {what_to_tell (whether|if)} there is $det {object $object_any} $on_at the {destination $placement}
    # questions without a command verb (person=me only when said)
    - $qask {what_to_tell who} (is|is there|is currently|is right now|is hanging out|is waiting) $at_loc the {destination $where}
    - $qask {what_to_tell who} is (in|inside|at|near|by|next to) the {destination $room_any} (right now|now|at the moment|today|)
    - $qask {what_to_tell who} (is|are) (sitting|standing|waiting|lying|hanging out) (in|at|on|near) the {destination $where}
    - $qask $at_loc the {destination $room_any}, {what_to_tell who} is there
    - $ask $tell_v {person $pron_me} {what_to_tell who} is $at_loc the {destination $where}
    - $qask (what|which) is the {what_to_tell $superl} {object $thing} $on_at the {destination $furniture}
    - $qask (what's|what is|which is) the {what_to_tell $superl} {object $category_singular} (that is|we have|) $on_at the {destination $furniture}
    - $qask $on_at the {destination $furniture}, (what|which) is the {what_to_tell $superl} {object ($thing|$category_singular)}
    - $qask {what_to_tell (which|what)} {object $category_singular} is $on_at the {destination $furniture}
    - $qask {what_to_tell (which|what)} {object $category} are (there|) $on_at the {destination $furniture}
    - $qask {what_to_tell what} (is|do you see|can you see|have we got|do we have) $on_at the {destination $furniture}
    - $qask {what_to_tell what} (is there|is lying|can you find|have you seen|is sitting) $on_at the {destination $furniture} (right now|now|)
    - $qask $on_at the {destination $furniture}, {what_to_tell what} (is there|do you see|can you see)
    - $ask $tell_v {person $pron_me} {what_to_tell what} (you see|there is|is lying) $on_at the {destination $furniture}
    - $qask {what_to_tell how many} {object $people_pl} (can you see|do you see|can you count|do we have) (in|at|near|by) the {destination $room_any} (right now|now|)
    - $qask {what_to_tell how many} {object $plural_thing} (are there|are|do you see|can you see|do we have) $on_at the {destination $where}
    - $qask $on_at the {destination $where}, {what_to_tell how many} {object $plural_thing} (are there|do you see|can you count)
    - $qask {what_to_tell how many} {object ($people_pl|$pose_adj $people_pl|$gesture_adj $people_pl|$people_pl wearing $clothes)} (are there|are|do you see) $at_loc the {destination $room_any}
    - $qask {what_to_tell how many $people_pl} (are|are currently) {object $state} $at_loc the {destination $room_any}
    - $qask {what_to_tell how many $people_pl} (in|at) the {destination $room_any} are (wearing {object $clothes}|{object $state})
    - $qask {what_to_tell where} (is|are) the {object $object_any}
    - $qask {what_to_tell where} (is|are) $owner {object $object_any}
    - $qask {what_to_tell where} (can i find|did you put|did i leave|do we keep|should i look for) (the|my|our) {object $object_any}
    - $qask what is the {what_to_tell $prop of the $person_desc} $at_loc the {destination $where}
    - $ask $tell_to_v the {what_to_tell $prop of the $person_desc $at_loc the $where} to {person $person_np} $at_loc the {destination $where}
    - $ask $tell_v {person $person_name} the {what_to_tell $prop of the $person_desc} $at_loc the {destination $where}
    - $ask (check and|) $tell_v {person $pron_me} {what_to_tell (what|which $category_singular)} is $on_at the {destination $furniture}
    - $ask $tell_v {person $pron_me} {what_to_tell how many} {object $plural_thing} $hes (are|there are) $on_at the {destination $where}
    - $ask let {person $pron_me} know {what_to_tell where} the {object $object_any} is
    - $ask let {person $pron_me} know {what_to_tell how many} {object $plural_thing} (are|there are|you see) $on_at the {destination $where}
    - $ask let {person $person_any} know {what_to_tell $tellable}
    - $ask let {person $pron_me} know {what_to_tell who} is $at_loc the {destination $where}
    - $ask let {person $pron_me} know (what|which) is the {what_to_tell $superl} {object ($thing|$category_singular)} $on_at the {destination $furniture}
    - $ask let {person $person_name} know {what_to_tell where} the {object $object_any} is
    - $ask (inform|notify|advise|update) {person $pron_me} (about|on|of|) {what_to_tell where} the {object $object_any} is
    - $ask $tell_v {person $pron_me} {what_to_tell how many} {object ($people_pl|$pose_adj $people_pl|$gesture_adj $people_pl|$people_pl wearing $clothes)} (you see|you can see|there are|are) $at_loc the {destination $room_any}
    - $ask $tell_v {person $person_name} $at_loc the {destination $where} {what_to_tell $tellable}
    - $ask $tell_v {person @person} {what_to_tell who} is $at_loc the {destination $where}
    - $ask $tell_v {person @person} {what_to_tell where} the {object $object_any} is
    - $ask $tell_v {person $pron_me} {what_to_tell what} is {destination @place}
    # counting questions as people ask them, the official generator's "tell me how many"
    # without its "tell me": the house's things, not world knowledge (that is `other`)
    - $qask {what_to_tell how many} {object $plural_thing} (are|are there|can i find|will i find|are left|are lying|are standing) (in|on|at|inside|under|around) the {destination $where}
    - $qask {what_to_tell how many} {object ($category|$plural_thing)} (are|are there|do we have) (in|on|at|inside) the {destination $where} (right now|now|at the moment|today|)
    # quantities in questions: with the noun, or in what_to_tell before the superlative
    - $qask (which|what) {object $qty_num ($plural_thing|$category)} (on|in|at|inside) the {destination $furniture} are the {what_to_tell $superl_any}
    - $qask (which|what) {object $qty_num ($plural_thing|$category)} are the {what_to_tell $superl_any} (on|in|at) the {destination $furniture}
    - $ask $tell_v {person $pron_me} the {what_to_tell $qty_num $superl_any} {object ($plural_thing|$category|things|objects|items)} $on_at the {destination $furniture}
    - $qask (what|which) are the {what_to_tell $qty_num $superl_any} {object ($plural_thing|$category)} $on_at the {destination $furniture}
    - $ask (let {person $pron_me} know|say) (what|which) are the {what_to_tell $qty_num $superl} {object ($plural_thing|$category)} $on_at the {destination $furniture}
    # clausal answers: the whole embedded clause is told
    - $ask $tell_v {person $tell_person} {what_to_tell $clause_q} (please|now|)
    - $ask (let|have) {person $tell_person} (know|hear) {what_to_tell $clause_q}
    - $ask (go|) (tell|remind) {person $person_any} (in|at) the {destination $where} {what_to_tell $clause_q}
    - $ask (tell|remind|inform) {person $tell_person} (that|) {what_to_tell $message}
    - $ask let {person $person_any} know (that|) {what_to_tell $message}
    - $ask let the {person $person_word} (in|at) the {destination $where} know (that|) {what_to_tell $message}
    - $ask (tell|inform|warn|notify) {person $person_name} (in|at) the {destination $where} that {what_to_tell $message}
    - $ask (say|mention|announce) to {person $person_any} that {what_to_tell $message}
    # a direct question about what the robot knows asks for its noun, a robot command
    - $qask $hes (what is|what's) the {what_to_tell (time|date|day|weather|temperature)} (now|right now|today|please|at the moment|)
    - $qask $hes what {what_to_tell (time|day|day of the week|date)} is it (now|right now|today|please|)
    - $qask $hes (what's|what is) {what_to_tell (today's date|your name|your team's name|the name of your team)} (please|again|)
    - (do you know|any idea|can you tell me|robot do you know) {what_to_tell what (time|day|day of the week) it is} (now|)
    - $hes what {what_to_tell (time|day)} is it (today|now|please|)
    - (sorry,|excuse me,|hey,|"hi,"|) (do you have|have you got|do you know|could you tell me) the {what_to_tell (time|date)} (please|by any chance|)
    - $qask $hes (what|which) {what_to_tell day} is (it|today) (today|now|)
    # superlatives and relative positions asked: the superlative is told, not the question word
    - $qask (which|what) {object ($thing|$category_singular|$obj_name)} $on_at the {destination $furniture} is the {what_to_tell $superl_any}
    - $qask (which|what) {object ($thing|$category_singular|$obj_name)} is the {what_to_tell $superl_any} (on|in|at) the {destination $furniture}
    - $qask (which|what) is the {what_to_tell $pos_superl} {object ($thing|$category_singular|$obj_name)} $on_at the {destination $furniture}
    - $qask (what's|what is|tell me) the {what_to_tell $prop_obj of the $superl_any} {object ($thing|$category_singular)} $on_at the {destination $furniture}
    - $ask $tell_v {person $pron_me} the {what_to_tell $prop_obj of the $superl_any} {object ($thing|$category_singular|$obj_name)} $on_at the {destination $furniture}
    - $ask (let {person $pron_me} know|$tell_v {person $pron_me}) (which|what) {object ($thing|$category_singular)} is the {what_to_tell $superl_any} $on_at the {destination $furniture}
  answer:
    - $ask $answer_v $question_word
    - $ask $answer_v $question_word (of|from|to) {person $person_any}
    - $ask $answer_v $question_word (of|from|to) {person $person_name} $at_loc the {destination $where}
    - $ask $answer_v $question_word (of|from|to) the {person $person_desc} $at_loc the {destination $where}
    - $ask $answer_v $question_word to the {person person} {destination @place}
    - $ask $answer_v {person @person} $question_word
    - $ask $answer_v $question_word of {person @person}
    - $ask let {person $person_any} ask you a question and answer it
    - $ask (let|have) {person $person_any} ask you (something|a question|their question|a quick question) (and answer it|and then answer it|and reply|)
    - $ask (allow|permit|get) {person $person_any} to ask you (something|a question|their question|a quick question) (and answer it|and then answer it|and reply|)
    - $ask (let|have) {person $person_any} ask you (some questions|a few questions) (and answer them|and reply|)
    - $ask (let|have) {person $person_any} quiz you (and answer|and reply|)
    - $ask let {person $person_name} $at_loc the {destination $where} ask you (something|a question) (and answer it|)
    - $ask allow {person $person_name} $at_loc the {destination $where} to ask you (something|a question) (and answer it|)
    # more verbs, described people, fronted places
    - $ask $answer_v $question_word (of|from) {person $person_np}
    - $ask $answer_v $question_word (of|from) {person $person_np} $at_loc the {destination $where}
    - $ask (help|assist) {person $person_any} with (a|their|his|her|some) (question|questions|quiz)
    - $ask (help|assist) {person $person_any} with (a|their|his|her|some) (question|questions) $at_loc the {destination $where}
    - (in|at) the {destination $room_any}, $ask $answer_v $question_word (of|from) {person $person_any}
    - $ask (see|find out) what {person $person_any} (wants to know|is asking|needs to know) and (answer|reply)
    - $ask (answer|reply to|respond to) {person $person_any} $at_loc the {destination $where}
    - $ask (answer|reply to|respond to) whatever {person $person_any} (asks|asks you|wants to know)
    - $ask (answer|reply to|respond to) (any question|the questions|whatever question) {person $person_any} (asks|has|asks you|may ask)
    - $ask (answer|respond to) {person @person} $at_loc the {destination $where}
    - $ask (take|handle|deal with) $question_word (of|from) {person $person_any}
    # a person named with a possessive is the person (the slot drops its 's: data/words.slot_value)
    - $ask (go and|go|come and|) $answer_v {person $any_name_possessive} (question|questions|quiz|riddle|question please)
    - $ask (go and|go|) $answer_v {person $any_name_possessive} (question|questions) $at_loc the {destination $where}
    - $ask $answer_v $question_word (of|from) $person_name, $correction (of|from) {person $person_name}
    - $ask $answer_v $hes $question_word (of|from) {person @person} {destination @place}
    # a possessive pronoun is the person as said, its referent the person named before
    - $ask (go|go and|) $answer_v ({person @person=his}|{person @person=her}|{person @person=their}) (question|questions|quiz|riddle) (please|now|)
    - $ask (go|go and|) $answer_v {person @person} (please|now|)
    - $ask (help|assist) {person @person} with (the|their|a|that) (question|quiz|riddle)
    # a fronted description taken up again by a pronoun, which is in no slot
    - the {person $person_fronted} (,|) $hes $ask (answer|respond to|reply to) (their|his|her) (question|questions|quiz)
  find:
    - $ask $find_v $det {object $object_any}
    - $ask $find_v $det {object $object_any} $at_loc the {destination $where}
    - $ask $find_v {person $person_name}
    - $ask $find_v {person $person_name} $at_loc the {destination $where}
    - $ask $find_v $det {person $person_desc} $at_loc the {destination $where}
    - $ask $find_v $det {person $person_desc}
    - $ask $find_v {object @object} $at_loc the {destination $where}
    - $ask $find_v {object @object}
    - $ask $find_v {person @person}
    - $ask (see if|check if|check whether) there is $det {object $object_any} $at_loc the {destination $where}
    - $ask $find_v (a|an|one|any) {object $category_singular} $at_loc the {destination $where}
    - $ask (look|search) for {person $person_name} in the {destination $room}
    - $ask (look|search) for $det {object $object_any} {destination (there|here)}
    - $ask $find_v the {person person} {destination @place}
    # "search the garage for a hammer", "look in the kitchen for mary"
    - $ask $search_v the {destination $where} for $det {object $object_any}
    - $ask $search_v the {destination $room_any} for {person $person_any}
    - $ask $look_v (in|around|inside|through|on|at) the {destination $where} for $det {object $object_any}
    - $ask $look_v (in|around|inside|at) the {destination $room_any} for {person $person_any}
    - $ask $search_v the {destination $room_any} to (find|locate|spot) $det {object $object_any}
    # described people and objects, possessives
    - $ask $find_v {person $person_np}
    - $ask $find_v {person $person_np} $at_loc the {destination $where}
    - $ask $find_v the {object $object_rel}
    - $ask $find_v the {object $object_rel} $at_loc the {destination $where}
    - $ask $find_v the {object $object_sel} $at_loc the {destination $where}
    - $ask $find_v $owner {object $object_any}
    - $ask $find_v $owner {object $object_any} $at_loc the {destination $where}
    - $ask $find_v $det {object $object_any} $at_loc the {destination $furniture} (in|of) the $room
    - $ask (see|check) (if|whether) {person $person_name} is $at_loc the {destination $where}
    - $ask (find out|verify|go see|go and check|look and see) (if|whether) {person $person_any} is (still|) (in|at|near|by) the {destination $where}
    - $ask $find_v $det {object $object_any} $lying $on_at the {destination $furniture}
    - $ask (check|see) (if|whether) there is {person (anyone|anybody|someone|somebody)} $at_loc the {destination $room_any}
    # fronted places
    - (in|at|on) the {destination $where}, $ask $find_v $det {object $object_any}
    - (in|at) the {destination $room_any}, $ask $find_v {person $person_any}
    # fillers and self-corrections
    - $ask $find_v the $hes_mid {object $object_any}
    - $ask $find_v $det {object $object_any} in the $room, $correction in the {destination $room_any}
    - $ask $find_v $person_name, $correction {person $person_name}, $at_loc the {destination $where}
    - $ask $hes $find_v {person $person_any} $hes $at_loc the {destination $where}
    - $ask $search_v {destination @place} for $det {object $object_any}
    - $ask $find_v {person @person} $at_loc the {destination $where}
    - $ask $look_v for {object @object} (in|around) the {destination $where}
    # going to a described person: the robot picks them out first
    - $ask $go_to {person $person_np}
    - $ask $go_to the {person $person_desc} (in|at|by|near) the {destination $where}
    - $ask $hes (go|walk|head) (over|up|) to {person (whoever is $gesture|someone who is $gesture|the $person_word who is $gesture|the $person_word who's $gesture)}
    # quantities and relations kept in the object
    - $ask $find_v {object $object_qty} $at_loc the {destination $where}
    - $ask $find_v the {object $object_rel_any}
    - $ask $find_v the {object $obj_name} (that's|that is|which is) (in|on|at|under) the {destination $furniture}
    - $ask $find_v {object (them|it)} (in|on|at|around) the {destination $furniture} (in|of) the $room
  guide:
    - $ask $guide_v {person $person_any} to the {destination $where}
    - $ask $guide_v {person $person_name} from the {source $where} to the {destination $where}
    - $ask $guide_v the {person $person_desc} from the {source $where} to the {destination $where}
    - $ask $guide_v {person @person} to the {destination $where}
    - $ask $guide_v {person @person} (back|) to {destination (here|there)}
    - $ask $guide_v {person @person} (out|outside)
    - $ask $guide_v {person $person_any} to (the|) {destination (exit|entrance|door|front door)}
    - $ask (guide|escort|lead|take|walk) {person $person_any} (out|outside) to the {destination (exit|front door|back door|main entrance|entrance|garden door)}
    - $ask (show|walk|see) {person $person_name} (out|) to the {destination (exit|door|front door|entrance|main door)} (please|now|)
    - $ask (help|assist) {person $person_any} to (get|go) to the {destination $where}
    - $ask $guide_v {person @person} from the {source $where} to the {destination $where}
    # described people; the person's place now is the source
    - $ask $guide_v {person $person_np} to the {destination $where}
    - $ask $guide_v the {person $person_desc} $at_loc the {source $where} to the {destination $where}
    - $ask $guide_v {person $person_name} $at_loc the {source $where} to the {destination $where}
    - $ask (show|give) {person $person_any} the way to the {destination $where}
    - $ask (show|give) {person $person_any} the way from the {source $where} to the {destination $where}
    - $ask $guide_v {person $person_any} (over|all the way|back|) to the {destination $where} (please|now|)
    - $ask (take|bring|walk|lead) {person $person_any} (out|outside|out of the house)
    - $ask (lead|take|escort) {person $person_any} out of the {source $room_any}
    - $ask (help|assist) {person $person_np} (to|) (find|reach|get to) the {destination $where}
    - $ask (lead|show) the way to the {destination $where} for {person $person_any}
    - from the {source $where}, $ask $guide_v {person $person_any} to the {destination $where}
    - $ask $guide_v {person $person_any} to the $where, $correction to the {destination $where}
    - $ask $guide_v {person $person_any} $hes to the $hes {destination $where}
    - $ask $guide_v {person @person} (over|back|) {destination @place}
    - $ask (show|give) {person @person} the way to the {destination $where}
    # going with someone to a place is guiding them there
    - $ask (go|walk|come|head|drive|move) (along|together|) with {person $person_any} (to|over to|all the way to|into) the {destination $where}
    - $ask (stay with|remain with|keep with|go with|walk with|keep close to) {person $person_any} until (you get to|you reach|you arrive at|they reach|they get to|you both reach) the {destination $where}
    - $ask (escort|accompany|walk|guide) {person $person_any} until (you reach|you get to|you arrive at|they reach) the {destination $where}
    - $ask (stay with|go with|walk with|escort|accompany) {person @person} until (you get to|you reach|they reach) the {destination $where}
    - $ask (go|walk|come) with {person @person} to the {destination $where}
    - $ask (walk|accompany|take) {person $person_any} (over|all the way|) to the {destination $furniture} (in|of) the $room
  follow:
    - $ask $follow_v {person $pron_me}
    - $ask $follow_v {person $person_any}
    - $ask $follow_v {person $person_name} to the {destination $where}
    - $ask $follow_v {person $person_name} from the {source $where} to the {destination $where}
    - $ask $follow_v {person @person}
    - $ask $follow_v {person @person} to the {destination $where}
    # where the person is now is the source (annotation.md: "follow the person at the exit")
    - $ask $follow_v the {person $person_desc} $at_loc the {source $where}
    - $ask $follow_v {person $pron_me} (around|) (please|now|)
    - $ask (stay with|come with|walk with) {person $pron_me}
    # more verbs, described people, destinations
    - $ask $follow_v {person $person_np}
    - $ask $follow_v {person $person_np} $at_loc the {source $where}
    - $ask $follow_v {person $person_np} to the {destination $where}
    - $ask $follow_v {person $person_name} $at_loc the {source $where}
    - $ask $follow_v the {person $person_desc} from the {source $where} to the {destination $where}
    - $ask $follow_v {person $person_any} (all the way|) (to|into) the {destination $room_any}
    - $ask $follow_v {person $pron_me} (to|into) the {destination $where}
    - $ask (come|walk|go) (behind|after) {person $pron_me} (to|into) the {destination $where}
    - $ask (come along with|come along behind|tag along with|stay behind) {person $pron_me}
    - $ask $follow_v {person $person_any} (wherever|anywhere) (they go|she goes|he goes)
    - $ask $follow_v $person_name, $correction {person $person_name}
    - $ask $follow_v $hes {person $person_np} $hes
    - $ask $follow_v {person @person} from {source @place} to the {destination $where}
    - $ask $follow_v {person @person} (all the way|) {destination @place}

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
  - i (left|put|forgot) my {object $object} (in|on) the {destination $where}
  - (i|we) (placed|stored|hid|kept|set|stashed|put|left) (my|our|the) {object $object_any} (in|on|under|behind|next to) the {destination $where} (yesterday|earlier|this morning|)
  - (i|we) (lost|misplaced|can't find|cannot find|couldn't find|forgot where i put) (my|our|the) {object $object_any}
  - (i think|i guess|i'm sure|maybe) (i|we) (left|forgot|dropped) (my|our|the) {object $object_any} (in|on|at) the {destination $where}
  - (i am|i'm) (thirsty|hungry|tired|bored|cold|hot|sleepy|sick|happy|sad|late)
  - (it is|it's) (cold|hot|dark|late|raining|sunny|too loud|noisy) (in here|outside|today|)
  - (my|the) (guests|friends|parents|kids|children|family) (are coming|will arrive|are here|are hungry) (soon|tonight|today|)
  - (there is|there's) (a party|a meeting|a game|a storm) (tonight|today|tomorrow|)
  - (how are you|who are you|do you like music|are you a robot)
  - (how much|how far|how long|how old) (is the moon|is paris|does it take|is the sun|is the eiffel tower)
  - $ask (remind me|set an alarm|set a timer|schedule a meeting) (at|for|in) (seven|ten minutes|noon|tomorrow)
  - $ask (check|read) (my email|the news|the weather forecast|my messages|the calendar)
  - $ask (fix|repair|paint|build) (the|a) (chair|table|door|fence|shelf|bike|car)
  - $ask (take|make) a (picture|photo|video|selfie|note) (of me|of us|)
  - (thank you|thanks|good job|well done|good morning|good night|goodbye|never mind|forget it|stop)
  - (hi|hello|hey) (buddy|everyone|again|friend|you)
  - (good morning|good evening|good afternoon|howdy) (there|buddy|everyone|again|)
  - (thanks|thank you|cheers|many thanks) (a lot|so much|very much|buddy|for that|)
  - (good|nice|great|excellent|perfect|awesome) (job|work|one) (buddy|)
  - (never mind|forget it|forget about it|cancel that|nothing|that's all|we're done|bye|goodbye|see you) (please|for now|then|)
  - $ask (iron|fold|sew) (the|my) (shirt|clothes|pants|towels)
  - the {object $object} is (broken|empty|dirty|missing|on the floor|gone|expensive)
  - (we|i) (ran out of|have no more|used up all the) {object $object}
  - (we are|we're|i am|i'm) (out of|all out of) {object $object}
  # world knowledge and chit-chat: questions, but not about the house
  - who (invented the telephone|discovered penicillin|wrote hamlet|painted the mona lisa|built the pyramids|invented the light bulb|was the first man on the moon)
  - (what|which) is the (biggest planet|longest river|tallest mountain|hottest desert|largest ocean|smallest country|oldest city|fastest animal) (in the world|on earth|)
  - how many (legs does a spider have|days are there in a year|players are on a soccer team|planets are in the solar system|continents are there|hours are in a day)
  - where is (paris|the eiffel tower|mount everest|brazil|the sahara|tokyo) (located|)
  - (who is|who's) (your favourite singer|the best football player|the president of france|the king of spain)
  - (what is|what's) (your favorite movie|the best football team|the meaning of life|your favourite food)
  - (how are you doing|how is it going|what's up|how was your day|are you happy|do you have feelings|can you dream|do you sleep|are you smart)
  - (what|which) (country|team) won the world cup (in two thousand eighteen|last time|)
  - (what|which) (country|city) has the (largest|smallest) population (in the world|in europe|)
  - (do you|can you) (speak|understand) (french|spanish|chinese|german|sign language)
  - (do you|would you) like (pizza|jokes|cats|the rain|music|football)
  - (what is|what's) (two plus two|ten times three|the square root of nine|a black hole|gravity|the speed of light)
  # context statements: the slots mark what a later command may refer to (@person, @object, @place)
  - "{person $person_name} is (at|in|by|near|waiting at|waiting in|standing at|sitting on|sitting at|next to) the {destination $where}"
  - "{person $person_name} (just arrived|is here|is new here|is visiting us|is our guest today|is coming over)"
  - "{person $person_name} (is|looks|seems|said they are) (thirsty|hungry|tired|lost|bored|cold)"
  - (my|our) (friend|guest|sister|brother|colleague|neighbour|boss|son|daughter) {person $person_name} is (here|waiting|visiting|coming)
  - (there is|there's) (a|an|some) {person $person_desc} (at|in|by|near) the {destination $where}
  - (my|the|our) {object $object_any} is (on|in|under|next to|somewhere in|behind) the {destination $where}
  - (there is|there's) (a|an|some) {object $object_any} (on|in|under|next to) the {destination $where}
  - (i think|i guess|maybe) (my|the) {object $object_any} is (in|on) the {destination $where}
  - "{person $person_name} (left|forgot|lost|dropped) (their|his|her) {object $object_any} (in|on) the {destination $where}"
  - (i|we) (bought|got|ordered) (a|an|some) (new|) {object $object_any} (today|yesterday|)
  - the {destination $room_any} is (a mess|dirty|too dark|cold|locked|where we eat)
  - (this|that) is (my|our) {object $object_any}
  - "{person $person_name} (likes|loves|prefers|always drinks) {object $object}"
  - (i|we) (never use|don't need|don't like) the {object $object_any}
  - (um|uh|hmm|well|okay|so) (let me think|wait a second|hold on|one moment|just a sec)
  # actions the robot does not have (however robot-like they sound)
  - $ask (pour|fill) (me|us|) (some|a glass of|a cup of|a bowl of) (water|milk|juice|wine|coffee|tea|cereal)
  - $ask (turn|switch) the (tv|television|radio|lights|fan|heater|dishwasher|washing machine) (on|off)
  - $ask (open|close|shut) the (fridge|oven|microwave|dishwasher|cupboard|drawer|cabinet|wardrobe|freezer|lid|door|window) (please|for me|)
  - $ask (dim|brighten|turn down|turn up) the (lights|music|volume|heating|thermostat)
  - $ask (wipe|dust|scrub|polish|mop|wash) the {destination $furniture} (please|)
  - $ask (make|change|strip) the bed (please|)
  - $ask (chop|slice|cut|peel|boil|fry|bake|heat up|microwave|warm up) (the|some|my) (onions|vegetables|bread|potatoes|eggs|soup|leftovers|milk|water)
  - $ask (empty|take out) the (trash|garbage|bins|dishwasher|recycling)
  - $ask (plug in|unplug|charge) the (lamp|phone|laptop|tv|kettle)
  # a voice assistant's requests in the robot's own verbs: nothing to carry, find or tell
  - $ask (find|look for|search for|look up|get|bring up|pull up|show|give) (me|us|) (a|some|the|) $info_thing
  - $ask (get|find|book|call|order) (me|us|) (a|an|the) $ride (for tonight|for tomorrow morning|to the airport|home|now|)
  - $ask (add|put|write) (a|some|the|) ($drink|$food|$any_object) (to|on) (my|the) $list_name
  - $ask (remove|take|delete|cross|strike) (the|) ($drink|$food|$any_object) (off|from) (my|the) $list_name
  - $ask (send|forward|email|text|share) (this|that|the|my) (message|email|photo|picture|file|link|document|location) (to $any_name|via email|on facebook|with $any_name|)
  - $ask (tweet|post to|email|write to|message) $someone_online (and|to) (say|tell them|let them know) (that|) $message
  # yes/no and general questions stay out of the domain
  - (is it raining|will it rain|is it going to rain|is it sunny|is it cold|will it snow) (outside|today|tomorrow|tonight|)
  - (what is|what's) the (weather|temperature) (in paris|in london|tomorrow|next week|in tokyo)
  # statements before a command: what they name is what its pronoun takes up
  - "{person $person_name} $has_question"
  - "{person $person_name} (is|is still) (looking for|asking for|waiting for) (you|some help|the robot)"
  - (i|we) (lost|misplaced|can't find|dropped|left behind|forgot) (my|our|the) {object $object_any} (somewhere|again|)

# Commands said as one sentence whose later part does not stand alone (annotation.md,
# "People's own words"): purpose clauses, counting, a statement and the command it explains,
# a get that a later command delivers.
chains:
  # purpose clauses: going somewhere, then what to do there
  - - motion: $ask $go_to the {destination $where}
    - (to|in order to|and|so you can|so that you can)
    - take: (get|fetch|grab|bring) {person $pron_me} $det {object $object_any}
  - - motion: $ask $go_to the {destination $room_any}
    - (to|in order to|and)
    - take: (get|fetch|grab|bring) ($det {object $object_any}|{object $object_qty}) for {person $person_any}
  - - motion: $ask $go_to the {destination $room_any}
    - (to|and|so you can)
    - find: ($find_v|look for) $det {object $object_any}
  - - motion: $ask $go_to the {destination $where}
    - (to|and|and then)
    - grasp: (pick up|grab|grasp) the {object $object_any}
  - - motion: $ask $go_to the {destination $room_any}
    - (to|and|and then)
    - meet: ($meet_v|talk to|check on) {person $person_name}
  - - motion: $ask $go_to the {destination $room_any}
    - (and|to|and then)
    - tell: (see|check|find out|look) {what_to_tell (who|what)} is {destination @place}
  - - motion: $ask $go_to the {destination $room_any}
    - (and|to|and then)
    - tell: (tell {person $pron_me}|let {person $pron_me} know) ({what_to_tell who} is|{what_to_tell how many people} are|{what_to_tell who} (is sitting|is waiting|lives)) {destination @place}
  # counting: finding the things, then telling how many where it is said
  - - find: $ask (count|count up|go count) (the|all the|) {object $plural_any} (in|on|at|inside) the {destination $where}
    - (and|and then|then)
    - tell: (tell|report to) {person $tell_person} {what_to_tell how many} (there are|you find|you found|you counted|there were|)
  - - find: $ask (count|count up) (the|all the|how many) {object $plural_any} (in|on|at) the {destination $where}
    - (and|and then|then)
    - tell: (let {person $tell_person} know|tell {person $tell_person}|report back to {person $pron_me})
  - - find: $ask (count|count up|go count) (the|all the|) {object $people_pl} (in|at) the {destination $room_any}
    - (and|then|and then)
    - tell: (tell {person $tell_person}|let {person $tell_person} know) {what_to_tell (how many|how many people)} (there are|you see|you counted|)
  # a statement naming what the command after it takes up
  - - other: "{person $person_name} $has_question"
    - (,|so||and|, now)
    - answer: $go_answer {person @person} (please|now|)
  - - other: "{person $person_name} $has_question"
    - (,|so|)
    - answer: $go_answer ({person @person=his}|{person @person=her}|{person @person=their}) (question|questions|quiz)
  - - other: (i|we) (lost|misplaced|can't find|cannot find|dropped|forgot where i put) (my|our|the) {object $object_any}
    - (,||so|and)
    - find: $ask ($look_v for|$find_v) {object @object} (in|around|inside) the {destination $where} (please|for me|)
  - - other: (i|we) (lost|misplaced|can't find|left) (my|our|the) {object $object_any} (somewhere|)
    - (,||so)
    - take: $ask (bring|get|fetch|find and bring) {object @object} (to|for) {person $pron_me}
  - - other: "{person $person_name} (is|seems|looks) (thirsty|hungry|bored|cold|tired)"
    - (,||so|please)
    - take: $ask $bring_v {person @person} $det {object $object_any}
  - - other: "{person $person_name} is (at|in|by|near|waiting at|sitting on) the {destination $where}"
    - (,||so|please)
    - guide: $ask $guide_v {person @person} to the {destination $where}
  # an action without a frame, then a command that keeps its own
  - - other: $ask (open|unlock|close) the (fridge|oven|microwave|dishwasher|cupboard|drawer|cabinet|wardrobe|freezer|box|door)
    - (and|and then|then)
    - take: ($bring_v {person $pron_me}|(get|fetch) {person $pron_me}) $det {object $object_any}
  # a get that a later command delivers is a grasp
  - - grasp: $ask (get|fetch) $det {object $object_any} $from_loc the {source $furniture}
    - (and|and then|then)
    - take: $deliver_v {object @object} to {person $person_any}
  - - grasp: $ask (get|fetch|grab) ($det {object $object_any}|{object $object_qty})
    - (and|and then|then)
    - place: $place_v {object @object} $on_loc the {destination $furniture}

# A fetch (^) followed by a command of `by` that refers back to what it names is the grasp
# that command's delivery begins with ("get the plates and put them in the sink").
delivered: {becomes: {take: grasp}, by: [take, place]}

# How often an instruction of several commands begins with a motion, beside the uniform draw
# (about 9 %): the official generator's chains and most referees' commands begin "go to the
# kitchen, ...", and a bare verb after that opening begins the next command.
leads: {motion: 0.25}

# How commands of one instruction are joined; connectives belong to no command.
connectives: [and, and, and then, then, ",", ", then", ", and", after that, afterwards, next,
              ", and then", and after that, "", "", also, ", next", once done, finally,
              and when you're done, and also, after you do that, "when you're done,", "and, um,",
              plus, and then please, once you're there, "then,", "okay, and"]
# Said before the first command; they belong to no command either.
prefixes: [hey robot, robot, please, um, uh, okay robot, excuse me, hi, hello robot, listen,
           so, well, ok, hey, "robot,", hey there, "excuse me, robot", sorry, "um, excuse me",
           hi there, "okay, so", "right,"]
# Said between commands by hesitant speakers.
fillers: [um, uh, er, hmm, please, like, you know, "okay,", i mean]
