# FBM3 (RoCKIn / ERL) frame grammar: slot values are whole spans, with articles, adjectives
# and, where they belong to the frame element, prepositions ("to the kitchen", "for the keys").
# Template language: src/robot_nlu/data/generator/template.py; conventions: docs/annotation.md.
#
# Span decisions (drawn from how HuRIC annotates its frame elements):
# - "look / search / check for X": the "for" belongs to the theme ("for the keys"); "find X": no
#   preposition. "find me X" and "find X for me": the "me" / "for me" belongs to no slot.
# - A relative clause or a description stays inside the theme ("the box that is on the chair",
#   "the book with the red cover"); after take/grab a bare place phrase also describes the theme
#   ("take the phone on the couch"); after bring/carry a single place phrase is the goal
#   ("bring the book near the lamp"); a description followed by a "to" goal stays in the theme.
# - A beneficiary turns fetching into BRINGING: "get me X", "grab X for me", "bring it to me"
#   (beneficiary "to me"); a bare "take / grab / pick up / get X" is TAKING (HuRIC's "go get
#   the book"), a bare "bring / fetch / carry X" is BRINGING (docs/annotation.md, "People's own
#   words in FBM3"), and a fetch that a later command delivers is TAKING ("get the apples and put them in the bowl"). A wish for a thing ("i need the keys", "can i have a coke") is a BRINGING of
#   that thing, with no beneficiary since none is said, unless a later command refers back to it
#   ("i need my watch, bring it to me"): then the wish is context, OTHER (templates marked ~).
# - Self-corrections: only the corrected part carries the slot ("go to the kitchen no the
#   bedroom" -> goal "the bedroom"); hesitations and restarts belong to no slot.
# - "back" before a place phrase is no part of the goal ("put it back on the shelf").
domain: fbm3

# Shared lists: $any_name, $any_name_possessive (people), $any_object, $any_place (things).
lexicon_files: [people, things]

lexicon:
  # ---- how the request is framed (belongs to the command, tagged O) ----------------------
  ask: ["", "", "", "", "", "", "", $polite, $polite, $polite, $wish]
  polite: [please, could you, could you please, can you, can you please, would you,
           would you please, robot, robot please, robot can you, "please robot", will you,
           hey robot, carefully, quickly, now, kindly, "please,", robot could you, okay robot]
  wish: [i need you to, i want you to, i would like you to, "i'd like you to", you should,
         "i'd appreciate it if you could", it would be great if you could, do you think you could,
         do me a favour and, be a dear and, if you could, maybe you could, "why don't you",
         i was wondering if you could, could you maybe, can you try to, try to, go ahead and,
         "you need to", "i'd love it if you could", is it possible for you to, you can]
  # Said after the command, before the next one.
  end: ["", "", "", "", "", "", "", "", "", "", please, please, thanks, thank you,
        "if you can", "if you don't mind", "if possible", right now, now, quickly, when you can,
        "when you have a moment", as soon as possible]
  # "go get the book" is one taking (HuRIC): the leading go / come is no motion of its own.
  go_and: ["", "", "", "", "", "", "", "", go, go and, come and, "go ahead and", run and]
  hes: ["", "", "", "", "", "", "", "", "", "", um, uh, er, like, "um like", hmm, "uh like"]
  restart: [um, uh, er, "i mean", sorry]
  corr: [no, "no no", sorry, "no sorry", i mean, "no i mean", "sorry i mean", "no wait", wait,
         actually, "actually no", "or rather", rather, "i meant", oops, "no not that", "er no"]

  # ---- things ---------------------------------------------------------------------------
  det: [the, the, the, the, the, the, a, a, an, my, my, my, $poss, $poss, this, that, some,
        your, our, one, ""]
  poss: [his, her, their, our, $any_name_possessive, $any_name_possessive, "my mom's",
         "my dad's", "my mother's", "my father's", "grandma's", "grandpa's", "my sister's",
         "my brother's", "my son's", "my daughter's", "my wife's", "my husband's", "the baby's",
         "the guest's", "my friend's", "the kids'"]
  adj: ["", "", "", "", red, blue, green, yellow, white, black, grey, brown, pink, orange,
        small, big, little, large, empty, full, clean, dirty, new, old, wooden, plastic, glass,
        metal, favourite, other, heavy, tall, round, striped]
  colour: [red, blue, green, yellow, white, black, grey, brown, pink, orange, purple, golden,
           silver, dark, light blue, striped]
  obj: [$object, $object, $object, $object, $adj $object, $adj $object, $any_object,
        $any_object, $adj $any_object, $category_singular,
        $portion, $portion]
  # A quantity stays in the span ("two clean glasses").
  np: [$det $obj, $det $obj, $det $obj, $det $obj, $det $obj, $det $obj, $qty_np]
  qty_np: [$qty $plural, $qty $adj $plural]
  qty: [two, three, four, five, a few, a couple of, both, several, all the, two of the]
  plural: [$category, cups, glasses, bottles, plates, books, apples, cans, boxes, pillows,
           bowls, spoons, forks, towels, mugs, napkins, oranges, bananas, batteries, magazines]
  # Descriptions that are part of the theme: relative clauses, "with" phrases, "that i left".
  desc_rel:
    - $np (that is|which is|"that's"|that are|which are|that was) $prep_at $loc_np
    - $np (lying|sitting|standing|left) $prep_at $loc_np
    - $np with the $colour (cover|lid|handle|label|cap|stripes|logo|sticker|dots|strap|top)
    - $np with (a|the) (broken|long|short|blue|red|black) (handle|lid|strap|cable|cord)
    - $np (that|which|) (i|you|my mother|my wife|$name|$any_name|the guests) (left|bought|dropped|used|had|brought|got|found) (yesterday|this morning|earlier|last night|before|)
    - $np (that is|which is|"that's") (red|blue|open|empty|full|broken|dirty|clean|on the left|on the right|closest to you|next to you)
  # A bare place phrase after the thing (a description after take / grab, and before a goal).
  desc_pp:
    - $np $near ($det|the) ($object|$any_object)
    - $np $near the ($placement|$location|$any_place)
    - $np $prep_at $loc_np
    - $np $near the $object $prep_on the ($placement|$any_place)
  desc: [$desc_rel, $desc_pp]
  near: [next to, near, beside, close to, behind, in front of, to the left of, to the right of,
         on the right side of, on the left side of, at the back of, on the far side of,
         on the left of, at the right of, on top of, under, by]
  things: [$np and $np, $np and $np, $np and also $np, "both $obj and $np"]

  # ---- places ---------------------------------------------------------------------------
  loc_np: [the $place, the $place, the $placement, the $placement, the $room, the $room,
           the $any_place, the $any_place, my $placement, the $adj $placement,
           the $placement in the $room, the ($placement|$location|$any_place) of the $room,
           the $location, the $location in the $room, the $placement on the (left|right),
           the (left|right) $placement, the $placement ($near) the $location,
           the (far end|front|back|corner|edge|side|middle|top) of the $placement]
  prep_at: [in, in, on, on, at, near, next to, beside, in front of, behind, under, on top of,
            inside, close to, by, over, in the center of, at the end of, to the left of,
            to the right of, around, underneath]
  prep_to: [to, to, to, to, into, in, towards, toward, inside, near, next to, in front of,
            close to, at, beside, behind, over to, up to, all the way to, in the direction of,
            as close as you can to]
  # Bringing moves the theme somewhere: directional prepositions only ("take the cup in the
  # kitchen" is a taking of the cup that is in the kitchen).
  prep_dir: [to, to, to, into, towards, toward, onto, over to, up to, down to,
             all the way to]
  # After bring / carry a single place phrase is where the theme ends up (HuRIC).
  prep_rest: [near, next to, close to, beside, on, onto, in, into, in front of, behind, on top of,
              under, to the left of, to the right of]
  prep_on: [on, on, on, in, in, into, inside, on top of, onto, near, next to, under, beside, at,
            in the center of, in front of, behind, to the left of, to the right of, underneath,
            over, by, inside of]
  prep_from: [from, from, from, off, out of, away from, from inside, from under, off of,
              from on top of]
  path_prep: [through, through, across, along, past, by, via, around, passing by,
              passing through, by crossing, going through, going past]

  # ---- people ---------------------------------------------------------------------------
  nm: [$name, $name, $any_name]
  ben: [me, me, me, me, us, him, her, them, $nm, $nm, $nm, my mother, my mom, my dad,
        my father, my son, my daughter, my wife, my husband, my friend, my sister, my brother,
        the guests, the guest, the kids, the children, grandma, grandpa, the visitor, the lady,
        the man, the person in the $room, the person (sitting|standing) (on|near|next to|by) the $placement,
        the woman next to the $location, everyone, the doctor, the boss, the baby, our guest]

  # ---- verbs ----------------------------------------------------------------------------
  go: [go, go, go, move, move, walk, navigate, drive, head, head over, come, get, proceed, run,
       roll, travel, make your way, hurry, get yourself, go on over, wander]
  go_ing: [going, moving, heading, walking, driving, coming, navigating, making your way,
           heading over]
  # find X (the theme has no preposition)
  find_v: [find, find, find, locate, locate, search, seek, spot, detect, track down, hunt down,
           try to find, identify]
  find_ing: [finding, locating, tracking down, spotting]
  # look for X (the "for" belongs to the theme)
  for_v: [look, look, search, search, check, look around, hunt, search around, look everywhere,
          search everywhere, have a look, go look, go looking, keep an eye out, scout around,
          look all over, dig around]
  for_ing: [looking, searching, checking, hunting, having a look]
  take_v: [take, take, take, grab, grab, pick up, pick up, collect, snag, retrieve,
           grasp, lift, catch, pick, take hold of, seize, pick out, lift up, get hold of]
  take_it: [take, take, grab, grab, collect, snag, retrieve, grasp, lift, catch, seize,
            take hold of, get hold of]
  take_ing: [taking, grabbing, picking up, collecting, retrieving, lifting, grasping]
  place_v: [put, put, put, place, place, set, leave, drop, lay, store, keep, hang, position,
            deposit, stick, stash, tuck, throw]
  place_down: [put down, set down, lay down, drop off, put away, place down]
  place_ing: [putting, placing, setting, leaving, dropping, laying, storing, keeping, hanging]
  # bring / take / carry X to a place
  bring_v: [bring, bring, take, take, carry, carry, deliver, move, bring back, get, fetch,
            transport, return]
  bring_ing: [bringing, taking, carrying, delivering, moving, fetching]
  # bring X (nothing else said)
  bring_bare: [bring, bring, bring, fetch, fetch, carry, deliver, bring over, bring along,
               fetch back, bring in, carry over]
  # bring me X
  ben_v: [bring, bring, bring, get, get, give, give, hand, pass, fetch, grab, bring back, toss,
          throw, serve, offer]
  ben_ing: [bringing, getting, giving, handing, passing, fetching, grabbing]
  # give X to someone
  to_v: [bring, give, give, hand, pass, take, carry, deliver, hand over, send, bring back,
         return, offer, serve, pass over, give back]
  # bring X for someone
  for_ben_v: [bring, bring, fetch, fetch, get, get, grab, carry, bring back, bring over]
  # ---- people's own words ----------------------------------------------------------------
  # A person described before the command that acts on them: the description is the slot.
  person_fr:
    - the (man|woman|guy|lady|person|girl|boy|kid|gentleman|visitor) (in|at|near|by|next to) $loc_np (with the glasses|wearing a $colour (shirt|jacket|hat|dress)|who is waving|with the $colour (hat|scarf|bag)|)
    - the (man|woman|guy|lady|person|girl|boy) (wearing a $colour (shirt|jacket|sweater)|with the (glasses|beard|hat)|who is (waving|sitting|standing|clapping)) (in|at|by) $loc_np
    - the (person|man|woman|kid) (sitting|standing|waiting) (on|at|by|next to) $loc_np
  superl: [biggest, smallest, heaviest, lightest, tallest, largest, left most, right most, nearest, furthest]
  clause_q: [what time it is, what day it is, what the date is, "what today's date is",
             what the weather is like, what your name is, who you are, what day of the week it is]
  message: [the guests have arrived, dinner is ready, the pizza is here, $nm is waiting,
            "i'll be late", the taxi is here, lunch is on the table, "it's time to go",
            the meeting starts soon, someone is at the door]
  tell_ben: [$nm, $nm, me, him, her, the kids, my mother, the guests, the cook, my wife, the visitor]
  want: [i need, i want, "i'd like", i would like, i could use, "i'd love", i really need,
         "i'd really like", "i'd prefer", i want to have, i need to have]

commands:
  MOTION:
    # short commands, many verbs
    - $ask $go $hes {goal $prep_to $loc_np} $end
    - $ask $go {goal $prep_to $room} $end
    - $ask $go (back|) {goal (to|into|towards) $loc_np} $end
    - $ask $go {goal (there|here|home|upstairs|downstairs|away|outside|inside|over there|back home|back there|in there|out there)} $end
    - $ask $go {goal @place} $end
    - $ask $go (back|) {goal (to|towards|near|next to|close to|over to) $nm} $end
    - $ask (enter|reach|approach|visit|get into|arrive at|return to|go inside) {goal $loc_np} $end
    - $ask (come|get|come back|get back|come over) {goal (here|there|to me|close to me|near me|over here|back here)} $end
    # paths
    - $ask $go {path $path_prep $loc_np} {goal $prep_to $loc_np} $end
    - $ask $go {goal $prep_to $loc_np} {path $path_prep $loc_np} $end
    - $ask $go {path $path_prep $loc_np} $end
    - $ask $go {path from $loc_np} {goal $prep_to $loc_np} $end
    - $ask (enter|reach) {goal $loc_np} {path (from|through|via|by) $loc_np} $end
    # directions only: no goal nor path
    - $ask $go (forward|backward|backwards|back|ahead|straight ahead|straight|a bit forward|a little back) $end
    # wishes and indirect requests
    - (would you mind|could you try|how about|do you mind) $go_ing {goal $prep_to $loc_np} $end
    - (i want you|i need you|i would like you|"i'd like you") (to be {goal (in|at|near|next to|by) $loc_np}|to go {goal $prep_to $loc_np}) $end
    - ("let's go"|"let's head"|"let's move"|time to go|off you go) {goal $prep_to $loc_np} $end
    # self-corrections and restarts: only the corrected part is the goal
    - $ask $go $prep_to $loc_np $corr {goal ($prep_to|) $loc_np} $end
    - $ask $go to the $restart {goal (to|into|towards|near) $loc_np} $end
    - $ask $go $hes to $restart {goal to $loc_np} $end
    # going back and going to people, in more words
    - $ask (come|get|go|head|hurry|run|walk|drive|move|navigate|make your way) back {goal $prep_to $loc_np} $end
    - $ask (turn around and|please) (go|head|come) back {goal (to|towards|into) $loc_np} $end
    - $ask ($go|come|come over|get) {goal (to|towards|near|next to|up to|over to) ($nm|$nm|my mother|my dad|the guest|the visitor|grandma|the kids)} $end
    # going to a person is a motion, the person in the goal
    - $ask $go {goal (to|up to|over to|towards) $nm (at|in|by|near|on|next to) $loc_np} $end
    - $ask $go {goal (to|up to|over to) the (lady|man|person|guy|woman|kid) (who is|"who's"|that is) (clapping|waving|sitting|standing|calling you) ((in|at|by) $loc_np|)} $end
  SEARCHING:
    # find X
    - $ask $go_and $find_v $hes {theme $np} $end
    - $ask $go_and $find_v {theme $np} {ground $prep_at $loc_np} $end
    - $ask $find_v {theme $desc_rel} $end
    - $ask $find_v {theme ($nm|$nm|the person|my mother|my son|the guest|the visitor)} ({ground $prep_at $loc_np}|) $end
    - $ask (find|find|find|locate|go find) (me|us) {theme $np} ({ground $prep_at $loc_np}|) $end
    - $ask $find_v {theme $np} for (me|us|my mother|my son|$nm) ({ground $prep_at $loc_np}|) $end
    - $ask $find_v {theme @object} $end
    - $ask $find_v {theme @object} {ground $prep_at $loc_np} $end
    - $ask $find_v {theme $np} {ground @place} $end
    # look for X
    - $ask $go_and $for_v $hes {theme for $np} $end
    - $ask $for_v {theme for $np} {ground $prep_at $loc_np} $end
    - $ask $for_v {theme for $desc_rel} $end
    - $ask $for_v {theme for ($nm|$nm|my mother|the guest|the kids)} ({ground $prep_at $loc_np}|) $end
    - $ask $for_v {theme for @object} ({ground $prep_at $loc_np}|) $end
    - $ask $for_v {ground $prep_at $loc_np} {theme for $np} $end
    - $ask (search|check|inspect|explore|scan|look through|go through|search through|comb|scour) {ground $loc_np} {theme for $np} $end
    - $ask (search|check|look through|go through) {ground (the house|the whole house|the flat|the apartment|everywhere|the whole $room)} {theme for $np} $end
    - $ask (see if|check if|check whether|find out if|look if|see whether) (there is|"there's"|there are) {theme $np} {ground $prep_at $loc_np} $end
    # fronted place
    - "{ground $prep_at $loc_np} $ask ($find_v {theme $np}|$for_v {theme for $np}) $end"
    - "(once you are|when you are|when you get|while you are) {ground in the $room} $ask ($find_v {theme $np}|$for_v {theme for $np}) $end"
    # wishes and indirect requests
    - (would you mind|could you try|do you mind) ($find_ing {theme $np}|$for_ing {theme for $np}) ({ground $prep_at $loc_np}|) $end
    - (i need|i want|"i'd like") you to ($find_v {theme $np}|$for_v {theme for $np}) ({ground $prep_at $loc_np}|) $end
    # self-corrections and restarts
    - $ask $find_v $np $corr {theme $np} ({ground $prep_at $loc_np}|) $end
    - $ask $for_v for $np $corr {theme (for|) $np} $end
    - $ask $find_v {theme $np} $prep_at $loc_np $corr {ground ($prep_at|) $loc_np} $end
    - $ask $for_v for the $restart {theme for $np} $end
    # people to find, and the place said first in other words
    - $ask $go_and $find_v {theme ($nm|my mother|my father|my son|my daughter|the guest|the visitor|the kids|grandma|my friend)} $end
    - $ask $go_and $for_v {theme for ($nm|my mother|my father|my daughter|the guest|the visitor|grandpa)} $end
    - "(while you're|when you're|if you are|as you are|since you are) {ground (in|at|near) the ($room|$placement|$any_place)} $ask ($find_v {theme $np}|$for_v {theme for $np}) $end"
  TAKING:
    # bare: take the towel, grab the cup, get the remote control; a get with no one named is a
    # taking, as HuRIC's "go get the book" and "get my coat from the closet"
    - $ask $go_and (get|go get|go and get|retrieve) $hes {theme $np} $end
    - $ask (get|go get|go and get|retrieve) {theme ($np|$desc_rel)} {source (from|out of|off|off of|from inside) $loc_np} $end
    - $ask $go_and $take_v $hes {theme $np} $end
    - $ask $go_and $take_v {theme $np} $end
    - $ask $take_v {theme $np} {source $prep_from $loc_np} $end
    - $ask $take_v {theme $np} {source from ($nm|my mother|the guest|my son|the kids)} $end
    - $ask $take_v {theme $np $prep_at $loc_np} $end
    - $ask $take_v {theme $desc} $end
    - $ask $take_v {theme $desc_rel} {source $prep_from $loc_np} $end
    - $ask $take_v {theme $things} ({source $prep_from $loc_np}|) $end
    - $ask $take_it {theme @object} $end
    - $ask $take_it {theme @object} {source $prep_from $loc_np} $end
    - $ask $take_it {theme @object} {source from @place} $end
    - $ask $take_v {theme (one|some|a few|two|all of them|one of them|the other one|both)} {source $prep_from $loc_np} $end
    - $ask (pick|lift|take) {theme $np} up $end
    - $ask (pick|lift) {theme $np} up {source $prep_from $loc_np} $end
    - $ask (pick|lift) {theme @object} up ({source $prep_from $loc_np}|) $end
    - $ask $take_v {theme $np with the $adj (handle|lid|cap|label|stripes)} $end
    # fronted source
    - "{source $prep_from $loc_np} $ask $take_v {theme $np} $end"
    # wishes and indirect requests
    - (would you mind|could you try|do you mind) $take_ing {theme $np} ({source $prep_from $loc_np}|) $end
    - (i need|i want|"i'd like"|i would like) you to $take_v {theme ($np|$desc)} $end
    # self-corrections and restarts
    - $ask $take_v $np $corr {theme $np} $end
    - $ask $take_v {theme $np} $prep_from $loc_np $corr {source ($prep_from|) $loc_np} $end
    - $ask $take_v (the|a|my) $restart {theme $np} $end
    - $ask $take_v {theme $np $near the $object} $end
    - $ask $take_v {theme $np ("that's"|that is|which is) (under|on|in|behind|inside) the ($object|$any_object)} $end
  PLACING:
    - $ask $place_v $hes {theme $np} {goal $prep_on $loc_np} $end
    - $ask $place_v {theme $np} (back|) {goal $prep_on $loc_np} $end
    - $ask $place_down {theme $np} {goal $prep_on $loc_np} $end
    - $ask $place_v {theme $desc_rel} {goal $prep_on $loc_np} $end
    - $ask $place_v {theme $things} {goal $prep_on $loc_np} $end
    - $ask $place_v {theme @object} (back|) {goal $prep_on $loc_np} $end
    - $ask $place_v {theme @object} {goal (there|here|down|back|away|in there|over there)} $end
    - $ask $place_v {theme @object} {goal @place} $end
    - $ask $place_v {theme $np} {goal @place} $end
    - $ask $place_v {theme $np} {goal (there|here|back|down|away|over there|in there)} $end
    - $ask $place_v {theme ($np|@object)} (back|) {goal (where it belongs|in its place|where it was|where you found it)} $end
    - $ask (throw|toss|chuck|dump) {theme ($np|@object)} {goal (in|into) the (trash|trash bin|bin|garbage|rubbish bin|$placement|$any_place)} $end
    - $ask (hang|hang up) {theme $np} {goal (on|in) the (coat rack|coat hanger|hook|wardrobe|closet|$placement|$any_place)} $end
    - $ask (drape|hang) {theme ($np|@object)} {goal (over|on|onto) the ($placement|$any_place|coat rack|door|chair)} $end
    # wishes and indirect requests
    - (would you mind|could you try|do you mind) $place_ing {theme $np} {goal $prep_on $loc_np} $end
    # self-corrections and restarts
    - $ask $place_v {theme ($np|@object)} $prep_on $loc_np $corr {goal ($prep_on|) $loc_np} $end
    - $ask $place_v $np $corr {theme $np} {goal $prep_on $loc_np} $end
    - $ask $place_v {theme $np} $prep_on the $restart {goal $prep_on $loc_np} $end
    - $ask $place_v {theme ($np|@object)} {goal (on|in|onto|into) the ($placement|$any_place) (in|of) the $room} $end
  BRINGING:
    # bare: bring the towel, fetch the newspaper, carry the box
    - $ask $go_and $bring_bare $hes {theme $np} $end
    - $ask $go_and $bring_bare {theme ($np|$desc_rel)} $end
    # beneficiaries
    - $ask $go_and $ben_v {beneficiary $ben} $hes {theme $np} $end
    - $ask $ben_v {beneficiary $ben} {theme $desc} $end
    - $ask $to_v {theme $np} {beneficiary to $ben} $end
    - $ask $to_v {theme $desc_rel} {beneficiary to $ben} $end
    - $ask $go_and $for_ben_v {theme $np} {beneficiary for $ben} $end
    - $ask $for_ben_v {theme ($np|$desc_rel)} {beneficiary for $ben} $end
    - $ask $for_ben_v {theme $np} {source $prep_from $loc_np} {beneficiary for $ben} $end
    - $ask $for_ben_v {theme $np} {beneficiary for $ben} {source $prep_from $loc_np} $end
    - $ask $ben_v {beneficiary $ben} {theme $things} $end
    # goals
    - $ask $bring_v {theme $np} {goal $prep_dir $loc_np} $end
    - $ask (bring|take|carry|move|get|fetch|transport) {theme ($np|@object)} back {goal (to|into|onto|in|on) $loc_np} $end
    - $ask (bring|carry|move) {theme $np} (over|) {goal (to the left of|to the right of|in front of|behind|next to|under|near|beside) $loc_np} $end
    - $ask $bring_v {theme $desc} {goal $prep_dir $loc_np} $end
    - $ask (bring|carry|move) {theme $np} {goal $prep_rest $loc_np} $end
    - $ask $bring_v {theme $np} {goal (here|there|over here|over there)} $end
    - $ask $bring_v {theme $things} {goal $prep_dir $loc_np} $end
    # sources
    - $ask $bring_v {theme $np} {source $prep_from $loc_np} {goal $prep_dir $loc_np} $end
    - $ask $bring_v {theme $np} {goal $prep_dir $loc_np} {source $prep_from $loc_np} $end
    - $ask $ben_v {beneficiary $ben} {theme $np} {source $prep_from $loc_np} $end
    - $ask $to_v {theme $np} {source $prep_from $loc_np} {beneficiary to $ben} $end
    - $ask $bring_bare {theme $np} {source $prep_from $loc_np} $end
    # references back
    - $ask $bring_v {theme @object} {goal (here|there|over here)} $end
    - $ask $to_v {theme @object} {beneficiary to (me|us)} $end
    - $ask $bring_v {theme @object} {goal $prep_dir $loc_np} $end
    - $ask $bring_v {theme @object} {goal @place} $end
    - $ask $to_v {theme @object} {beneficiary to $ben} $end
    - $ask $ben_v {beneficiary @person} {theme $np} $end
    - $ask $to_v {theme $np} {beneficiary to @person} $end
    - $ask $for_ben_v {theme @object} {beneficiary for $ben} $end
    - $ask $bring_v {theme $np} {source from @place} {goal $prep_dir $loc_np} $end
    - $ask $to_v {theme $np} {goal $prep_dir $loc_np} {source $prep_from $loc_np} $end
    - $ask (serve|offer) {theme $np} {beneficiary to $ben} $end
    # fronted source
    - "{source $prep_from $loc_np} $ask ($ben_v {beneficiary $ben} {theme $np}|$bring_v {theme $np} {goal $prep_dir $loc_np}) $end"
    # wishes (~): the thing wanted is brought, nobody is named, so no beneficiary; context
    # (OTHER) when a later command refers to it ("i need my watch, bring it to me")
    - ~ $want {theme ($np|$desc_rel)} $end
    - ~ $want {theme $np} {source $prep_from $loc_np} $end
    - ~ (can|could|may) i (have|get|please have|please get|borrow) {theme $np} ({source $prep_from $loc_np}|) $end
    - (would you mind|could you try|do you mind) $ben_ing {beneficiary (me|us|$nm|my mother)} {theme $np} $end
    - (would you mind|do you mind) $bring_ing {theme $np} {goal $prep_dir $loc_np} $end
    - (would you mind|do you mind) $bring_ing {theme $np} {beneficiary to $ben} $end
    # self-corrections and restarts
    - $ask $ben_v {beneficiary $ben} $np $corr {theme $np} $end
    - $ask $to_v {theme ($np|@object)} to $ben $corr {beneficiary (to|) $ben} $end
    - $ask $bring_v {theme ($np|@object)} $prep_dir $loc_np $corr {goal ($prep_dir|) $loc_np} $end
    - $ask $ben_v {beneficiary $ben} (the|a|my) $restart {theme $np} $end
    # fetch / move X (from L) with no one named: brought all the same
    - ^ $ask $go_and (fetch|go fetch|fetch back) $hes {theme $np} $end
    - ^ $ask (fetch|go fetch|go and fetch) {theme ($np|$desc_rel)} {source (from|out of|off|off of|from inside) $loc_np} $end
    - $ask (move|shift) {theme $np} {source from $loc_np} {goal (to|onto|into) $loc_np} $end
    - $ask (get|fetch|grab) {beneficiary (me|us|$nm)} {theme $qty_np} ({source $prep_from $loc_np}|) $end
    # a fronted description of the beneficiary; the pronoun that takes it up is in no slot
    - "{beneficiary $person_fr} $hes (,|) $ask (give|hand|bring|pass|take) (him|her|them) {theme $np} $end"
    - "{beneficiary $person_fr} (,|) $ask $to_v {theme $np} to (him|her|them) $end"

other:
  # devices, housework, entertainment
  - $ask (turn|switch) (on|off) the (radio|lights|light|tv|television|heater|fan|oven|coffee machine|dishwasher|computer|stove|washing machine)
  - $ask (turn|switch) the (radio|lights|tv|heater|coffee machine|dishwasher) (on|off)
  - $ask (open|close|lock|unlock|shut) the (window|windows|curtains|blinds|door|fridge|gate|drawer|bottle|jar|box)
  - $ask (wash|do|dry|clean) the (dishes|laundry|floor|windows|car|bathroom|clothes)
  - $ask (cook|make|prepare) (dinner|lunch|breakfast|a cake|coffee|pancakes|a sandwich|the bed)
  - $ask (sing|play) (a song|some music|the piano|a game|chess)
  - $ask (dance|jump|sit down|stand up|spin around|wait here|stop|wait|release it|release the $object)
  - $ask (call|phone|text) (my mom|the police|a taxi|an ambulance|the doctor|$name|$any_name)
  - $ask (water|feed) the (plants|flowers|cat|dog|fish)
  - $ask (vacuum|sweep|mop|tidy up|clean) {ground the $room}
  - $ask (control|check|watch|monitor|stir|heat|cut|slice|fill|empty|pour|open|inspect|examine|clean) {theme the $object}
  - $ask (inspect|examine) {ground the ($room|$placement)}
  - $ask (remind me|set an alarm|set a timer) (at|for|in) (seven|ten minutes|noon|tomorrow)
  - $ask (take|make) a (picture|photo|video) (of me|of us|)
  - $ask (connect|plug|attach) the (laptop|tv|charger|microwave|lamp|printer) (to|into) the (socket|wall|internet|router|power outlet)
  - $ask (disconnect|unplug) (yourself|the tv|the laptop|the toaster) (from the socket|from the wall|from the power supply|)
  - $ask (check if|check whether|tell me if) the (oven is hot|lights are off|lights are on|door is locked|coffee is ready|window is open|tv is on|water is boiling)
  - $ask look at (me|$nm|the (window|door|tv|ceiling|camera|painting))
  - $ask (charge your battery|recharge|shut down|power off|restart|go to sleep|wake up|calm down|be quiet|speak louder|speak slower|stop talking|repeat that|say that again|introduce yourself|say hello|wave at me|nod)
  - $ask (order|buy) (a pizza|groceries|some flowers|a ticket|new shoes) (online|)
  - $ask (fix|repair|paint) (the|a) (chair|table|door|fence|shelf|bike)
  - $ask (iron|fold|sew) (the|my) (shirt|clothes|pants|towels)
  - $ask (tell me|read me) (a joke|a story|the news|the weather|the time|your name|a poem)
  # questions
  - what is the (capital|population|currency) of (france|germany|japan|italy|spain|canada)
  - (what time is it|"what's the time"|how are you|who are you|what is your name|how old are you|"what's the weather like"|what day is it today|what can you do|are you ok|do you like music|who made you|where are you from)
  - how many ($category|chairs|people|windows|doors) are (there|) (in|on) the ($room|$placement)
  - (what is|"what's") (on|in|under) the ($placement|$room)
  # context statements: their mentions are what later commands refer to
  - i (lost|forgot|dropped|misplaced|"can't find"|left|broke|spilled) {theme (my|the|a) $obj}
  - i (left|put|forgot|dropped) {theme (my|the|a) $obj} {ground (in|on|under|next to|near) the ($place|$any_place)}
  - (i|we) (lost|misplaced|"can't find"|cannot find|"couldn't find"|have lost|forgot where i put) {theme (my|the|a|our) $obj}
  - (i think i|i probably|i must have|i accidentally|my son|my wife|somebody|the kids) (left|put|dropped|forgot|spilled|hid) {theme (my|the|a|his|her|our) $obj} {ground (in|on|under|next to|near|behind) the ($place|$placement|$any_place)}
  - (there is|"there's"|there are) {theme (a|an|some|the|two) $obj} {ground (in|on|under|next to|near|behind) the ($place|$any_place)}
  - "{theme (my|the|your|$poss) $obj} (is|are) {ground (in|on|under|next to|near|behind|inside) the ($place|$any_place)}"
  - "{theme (my|the|your|$poss) $obj} (is|are) (broken|empty|dirty|missing|too heavy|hot|cold|wet|sticky|expensive|new)"
  - "{beneficiary ($nm|my mother|my son|the guest|grandma)} is (in|at) {ground the ($room|$placement)}"
  - "{beneficiary ($nm|my mother|my son|the guest|grandma|my wife)} (is|feels) (thirsty|hungry|cold|tired|sick|bored)"
  - "{beneficiary ($nm|my friend|my sister|a guest)} (is coming|will arrive|is here|is waiting) (soon|tonight|at the door|)"
  - (this is|here is|"here's") {ground (the|my|a) ($room|$placement|$any_place)}
  - this is (a|the) $room with (a|two|three|some) (beds|lamps|chairs|windows|pictures|tables|plants)
  - (you are|"you're"|we are|"we're") (in|at) {ground the ($room|$placement)}
  - "{ground the ($placement|$location)} is (on your left|on your right|behind you|in front of you|in the $room|next to the $location)"
  - (i am|"i'm") (thirsty|hungry|tired|bored|cold|hot|sleepy|sick|back|home|going to bed|leaving)
  - (it is|"it's") (cold|hot|dark|late|raining) (in here|outside|today|)
  - (my|the) (guests|friends|parents|kids) (are coming|will arrive|are here|are hungry) (soon|tonight|)
  # greetings and thanks that are not also prefixes or $end words, so one text has one reading
  - (good job|well done|good morning|good night|goodbye|never mind|forget it|cancel that|see you later|that's all|ok that's it)
  - (hi|hello|hey) (there|buddy|again|everyone)
  - (good morning|good evening|howdy) (there|buddy|again|)
  - (thanks|thank you|cheers|many thanks) (a lot|so much|very much|for that|for your help)
  - (how are you|how old are you|where are you from|who built you|what are you|do you have a name|are you busy) (today|robot|)
  # questions, clausal answers, superlatives asked, answering, greeting, going with, guiding
  # and following: no FBM3 frame
  - $ask (tell|remind) $tell_ben $clause_q
  - $ask let $tell_ben know (that|) $message
  - $ask (tell|inform|remind) $tell_ben that $message
  - (which|what) $qty ($plural) (on|in|at) $loc_np (are|is) the $superl
  - (which|what) ($category_singular|thing|object|item) (on|in|at) $loc_np is the $superl
  - ("what's"|what is|tell me) the (name|colour|size|brand) of the $superl (thing|object|item|$category_singular) (in|on|at) $loc_np
  - (which|what) is the $superl (cup|mug|thing|object|$category_singular) (on|in) $loc_np
  - (who is|"who's") (in|at|by) $loc_np (right now|now|)
  - (what time is it|what day is it|"what's the date"|"what's the weather"|"what's today's date") (now|today|please|)
  - $ask (go|) (answer|respond to|reply to) ($any_name_possessive|his|her|their|the guest's|my mom's) (question|questions|quiz)
  - $ask (go|) (answer|help) ($nm|him|her|them) (please|)
  - $ask (greet|say hello to|welcome|introduce yourself to) ($nm|the guests|the visitor|him|her) ((in|at) $loc_np|)
  - $ask (go|walk|come|stay) with ($nm|him|her|me|them) (to|until you reach|until you get to) $loc_np
  - $ask (guide|escort|lead|accompany) ($nm|him|her|the guest|the visitor) (to|towards) $loc_np
  - $ask (follow|go after|walk behind) ($nm|me|him|her|the (man|woman|person) (in|at) $loc_np) ((to|into) $loc_np|)
  # a voice assistant's requests in the robot's own verbs: nothing to carry, find or tell
  - $ask (find|look for|search for|look up|get|bring up|pull up|show|give) (me|us|) (a|some|the|) $info_thing
  - $ask (get|find|book|call|order) (me|us|) (a|an|the) $ride (for tonight|for tomorrow morning|to the airport|home|now|)
  - $ask (add|put|write) (a|some|the|) ($drink|$food|$any_object) (to|on) (my|the) $list_name
  - $ask (remove|take|delete|cross|strike) (the|) ($drink|$food|$any_object) (off|from) (my|the) $list_name
  - $ask (send|forward|email|text|share) (this|that|the|my) (message|email|photo|picture|file|link|document|location) (to $any_name|via email|on facebook|with $any_name|)
  - $ask (tweet|post to|email|write to|message) $someone_online (and|to) (say|tell them|let them know) (that|) $message
  # actions without a frame
  - $ask (pour|fill) (me|us|) (some|a glass of|a cup of) (water|milk|juice|wine|coffee|tea)
  - $ask (boil|heat up|warm up|microwave|fry|chop|slice|peel) (the|some|my) (water|milk|soup|leftovers|onions|potatoes|eggs|bread)
  - $ask (wipe|dust|scrub|polish) {ground the ($placement|$any_place)}
  - $ask (make|change) the bed
  - $ask (empty|take out) the (trash|garbage|bins|recycling|dishwasher)
  - (is it raining|will it rain|is it going to rain|will it snow|is it cold) (outside|today|tomorrow|)
  - "{beneficiary $nm} (has a question|has some questions|wants to ask you something|has a question for you)"

# Commands said as one sentence whose later part does not stand alone.
chains:
  # purpose clauses: MOTION, then the purpose's frame
  - - MOTION: $ask $go {goal $prep_to $loc_np}
    - (to|in order to|and|so you can)
    - BRINGING: (get|fetch|grab|bring) {beneficiary (me|us)} {theme $np}
  - - MOTION: $ask $go {goal (to|into) $loc_np}
    - (to|and|so you can)
    - SEARCHING: ($find_v {theme $np}|$for_v {theme for $np})
  - - MOTION: $ask $go {goal (to|into) $loc_np}
    - (to|and)
    - TAKING: (pick up|grab|take) {theme $np}
  - - MOTION: $ask $go {goal (to|into|over to) $loc_np}
    - (and|to)
    - OTHER: (see|check|find out) (who|what) is there
  # counting: SEARCHING, then the telling, which has no frame
  - - SEARCHING: $ask (count|count up|go count) {theme (the|all the) $plural} {ground (in|on|at|inside) $loc_np}
    - (and|and then|then)
    - OTHER: (tell|report to) ($tell_ben) (how many there are|how many you find|the number|)
  # a statement naming what the command after it takes up
  - - OTHER: (i|we) (lost|misplaced|"can't find"|cannot find|dropped) {theme (my|the|our) $obj}
    - (,||so|and)
    - SEARCHING: $ask ($for_v {theme for @object}|$find_v {theme @object}) {ground $prep_at $loc_np} $end
  - - OTHER: "{beneficiary ($nm|my mother|my son|the guest|grandma)} (is|feels|seems) (thirsty|hungry|cold|bored)"
    - (,||so|please)
    - BRINGING: $ask $ben_v {beneficiary @person} {theme $np} $end
  # a get that a later command delivers is a TAKING
  - - TAKING: $ask (get|fetch) {theme $np} ({source $prep_from $loc_np}|)
    - (and|and then|then)
    - PLACING: $place_v {theme @object} {goal $prep_on $loc_np}
  - - TAKING: $ask (get|fetch) {theme $np} {source $prep_from $loc_np}
    - (and|and then|then)
    - BRINGING: $to_v {theme @object} {beneficiary to $ben}
  # an action without a frame, then a command that keeps its own
  - - OTHER: $ask (open|unlock) the (fridge|cupboard|drawer|oven|cabinet|box|door)
    - (and|and then|then)
    - BRINGING: $ben_v {beneficiary (me|us)} {theme $np}

# A fetch (^) followed by a command of `by` that refers back to what it names is a TAKING
# ("get the apples and put them in the bowl").
delivered: {becomes: {BRINGING: TAKING}, by: [BRINGING, PLACING]}

connectives: [and, and, and then, then, ",", ", then", ", and", after that, afterwards, next, "", "", "", also,
              and after that, ", and then", once done, when you are done, finally]
prefixes: [robot, hey robot, please, um, uh, okay robot, excuse me, hello robot, so, ok, well, listen, hey,
           "um so", "uh robot", hmm]
fillers: [um, uh, er, please, hmm, like]
