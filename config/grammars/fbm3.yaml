# FBM3 (RoCKIn / ERL) frame grammar: slot values are whole spans, with articles, adjectives
# and, where they belong to the frame element, prepositions ("to the kitchen", "for the keys").
domain: fbm3

lexicon:
  ask: ["", "", "", please, could you, could you please, can you, can you please, would you,
        would you please, i need you to, i want you to, i would like you to, robot, robot please,
        robot can you, "please robot", will you, hey robot, carefully, quickly, now]
  det: [the, the, the, a, an, some, my, this, that, these, those, all the, your, our, one, two]
  adj: ["", "", "", red, blue, green, yellow, white, black, small, big, little, large, empty,
        full, clean, dirty, new, old, wooden, plastic, glass, metal, favourite, other]
  obj: [$object, $object, $object, $adj $object, $category_singular, $object (pack|box|can|bottle|bag|jar),
        (glass|cup|bottle|can|pack|box|piece|bowl|plate|bag|jar) of $object]
  np: [$det $obj]
  loc_np: [the $place, the $placement, the $room, my $placement, the $adj $placement, the $placement in the $room]
  prep_at: [in, on, at, near, next to, beside, in front of, behind, under, on top of, inside,
            close to, by, over, in the center of, at the end of, to the left of, to the right of]
  prep_to: [to, into, in, towards, toward, inside, near, next to, in front of, close to, at, beside, behind]
  # Bringing moves the theme somewhere: directional prepositions only ("take the cup in the
  # kitchen" is a taking of the cup that is in the kitchen).
  prep_dir: [to, to, into, towards, toward, onto, over to, back to, up to, down to]
  prep_on: [on, in, into, inside, on top of, onto, near, next to, under, beside, at, in the center of]
  prep_from: [from, off, out of, away from]
  go: [go, move, walk, navigate, drive, head, come, get, proceed, run, roll, reach]
  find_v: [find, locate, look for, search for, search, seek, spot, check for, look around for,
           track down, detect]
  find_for: [look for, search for, check for, look around for, seek]
  take_v: [take, grab, get, pick up, fetch, collect, grasp, lift, pick, hold, catch]
  place_v: [put, place, leave, set, drop, position, lay, store, deposit, put down, hang, move]
  bring_v: [bring, fetch, carry, take, get, deliver, give, hand, pass, bring back]
  ben: [me, me, us, him, her, them, $name, my mother, my son, the guests, my friend, the kids, grandma]

commands:
  MOTION:
    - $ask $go {goal $prep_to $loc_np}
    - $ask $go {goal $prep_to $room}
    - $ask $go {goal (there|here|back|home|upstairs|downstairs|away|outside|inside)}
    - $ask $go {goal @place}
    - $ask $go {path (through|across|along|past|by|via) $loc_np} {goal $prep_to $loc_np}
    - $ask $go {goal $prep_to $loc_np} {path (through|across|along|past|via) $loc_np}
    - $ask (enter|reach|approach|visit) {goal $loc_np}
    - $ask (come|get) (over|) {goal (here|there|to me|close to me|near me)}
  SEARCHING:
    - $ask $find_v {theme $np}
    - $ask $find_v {theme $np} {ground $prep_at $loc_np}
    - $ask (look for|search for|check for) {theme $np}
    - $ask (search|check|inspect|explore) {ground $loc_np} {theme for $np}
    - $ask $find_for {theme $np} {ground $prep_at $loc_np}
    - $ask $find_v {theme @object}
    - $ask $find_v {theme @object} {ground $prep_at $loc_np}
    - $ask (look|search|check) {ground $prep_at $loc_np} {theme for $np}
    - $ask (see if|check if|check whether) there is {theme $np} {ground $prep_at $loc_np}
  TAKING:
    - $ask $take_v {theme $np}
    - $ask $take_v {theme $np} {source $prep_from $loc_np}
    - $ask $take_v {theme $np $prep_at $loc_np}
    - $ask $take_v {theme @object}
    - $ask $take_v {theme @object} {source $prep_from $loc_np}
    - $ask $take_v {theme (one|some|a few|two|all of them)} {source $prep_from $loc_np}
    - $ask (pick|lift) {theme $np} up
    - $ask $take_v {theme $np with the $adj (handle|lid|cap|label|stripes)}
  PLACING:
    - $ask $place_v {theme $np} {goal $prep_on $loc_np}
    - $ask $place_v {theme @object} {goal $prep_on $loc_np}
    - $ask $place_v {theme @object} {goal (there|here|down|back)}
    - $ask $place_v {theme $np} {goal (there|here|back|down|away)}
    - $ask $place_v {theme $np} {goal (back|) $prep_on $loc_np}
    - $ask (throw|toss) {theme $np} {goal (in|into) the (trash|trash bin|bin|$placement)}
  BRINGING:
    - $ask $bring_v {beneficiary $ben} {theme $np}
    - $ask $bring_v {theme $np} {beneficiary to $ben}
    - $ask $bring_v {theme $np} {goal $prep_dir $loc_np}
    - $ask $bring_v {theme $np} {goal (here|there)}
    - $ask $bring_v {theme $np} {source $prep_from $loc_np} {goal $prep_dir $loc_np}
    - $ask $bring_v {beneficiary $ben} {theme $np} {source $prep_from $loc_np}
    - $ask $bring_v {theme $np} {source $prep_from $loc_np} {beneficiary to $ben}
    - $ask $bring_v {theme @object} {goal (here|there|to me)}
    - $ask $bring_v {theme @object} {goal $prep_dir $loc_np}
    - $ask $bring_v {theme @object} {beneficiary to $ben}
    - $ask $bring_v {beneficiary $ben} {theme @object}
    - $ask $bring_v {theme $np} {goal $prep_dir $loc_np} {source $prep_from $loc_np}
    - $ask (serve|offer) {theme $np} {beneficiary to $ben}

other:
  - $ask (turn|switch) (on|off) the (radio|lights|light|tv|television|heater|fan|oven|coffee machine|dishwasher|computer|stove|washing machine)
  - $ask (turn|switch) the (radio|lights|tv|heater|coffee machine|dishwasher) (on|off)
  - $ask (open|close|lock|unlock|shut) the (window|windows|curtains|blinds|door|fridge|gate|drawer)
  - what is the (capital|population|currency) of (france|germany|japan|italy|spain|canada)
  - $ask (wash|do|dry|clean) the (dishes|laundry|floor|windows|car|bathroom|clothes)
  - $ask (cook|make|prepare) (dinner|lunch|breakfast|a cake|coffee|pancakes|a sandwich|the bed)
  - $ask (sing|play) (a song|some music|the piano|a game|chess)
  - $ask (dance|jump|sit down|stand up|spin around|wait here|stop|wait|release it|release the $object)
  - $ask (call|phone|text) (my mom|the police|a taxi|an ambulance|the doctor|$name)
  - $ask (water|feed) the (plants|flowers|cat|dog|fish)
  - $ask (vacuum|sweep|mop|tidy up|clean) {ground the $room}
  - $ask (control|check|watch|monitor|stir|heat|cut|slice|fill|empty|pour|open) {theme the $object}
  - i (lost|forgot|dropped|misplaced|can't find|left) {theme my $object}
  - i (need|want|would like) {theme (my|some|a|the) $object}
  - (there is|there's|there are) {theme (a|an|some|the) $object} {ground (in|on) the $place}
  - "{theme (my|the) $object} (is|are) {ground (in|on) the $place}"
  - (i am|i'm) (thirsty|hungry|tired|bored|cold|hot|sleepy|sick)
  - (it is|it's) (cold|hot|dark|late|raining) (in here|outside|today|)
  - (thank you|thanks|good job|well done|hello|hi robot|good morning|goodbye|never mind)
  - $ask (remind me|set an alarm|set a timer) (at|for|in) (seven|ten minutes|noon|tomorrow)
  - $ask (take|make) a (picture|photo|video) (of me|of us|)

connectives: [and, and, and then, then, ",", ", then", ", and", after that, afterwards, next, "", "", "", also]
prefixes: [robot, hey robot, please, um, uh, okay robot, excuse me, hello robot, so, ok]
fillers: [um, uh, er, please]
