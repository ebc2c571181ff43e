# The command types of the official RoboCup@Home GPSR generator (2023 onwards), in our template
# language and annotated as shared/docs/annotation.md says ("Questions, descriptions and the
# 2023+ competition forms"). Written from reading RoboCupAtHome/CommandGenerator; none of its
# code. Each command type is said as its parts go: a phrase of one action, the words between
# phrases, or a follow-up drawn from a group (the generator's FOLLOWUP routing).
domain: gpsr

# The lists that carry the command's information: each of their words must land in a slot
# (`bench competition` counts how many do). The arena gives $name, $room, $placement,
# $location (every location, placements included), $object, $category and $category_singular.
mentions: [name, room, placement, location, object, category, category_singular, gesture_person,
           pose_person, gesture_persons, pose_persons, colour_clothe, colour_clothes, person_info,
           comparison, talk]
# The generator never says a place twice in one command ("put it on the {plcmtLoc2}": another
# placement than the one it was taken from); we keep every place of a command distinct.
distinct: [room, placement, location]

lexicon:
  # ---- verbs, as the generator's verb lists have them --------------------------------
  take_verb: [take, get, grasp, fetch]
  place_verb: [put, place]
  deliver_verb: [bring, give, deliver]
  bring_verb: [bring, give]
  go_verb: [go, navigate]
  find_verb: [find, locate, look for]
  talk_verb: [tell, say]
  answer_verb: [answer]
  meet_verb: [meet]
  tell_verb: [tell]
  greet_verb: [greet, salute, say hello to, introduce yourself to]
  follow_verb: [follow]
  guide_verb: [guide, escort, take, lead]
  # ---- people ------------------------------------------------------------------------
  gesture_person: [waving person, person raising their left arm, person raising their right arm,
                   person pointing to the left, person pointing to the right]
  pose_person: [sitting person, standing person, lying person]
  gesture_persons: [waving persons, persons raising their left arm, persons raising their right arm,
                    persons pointing to the left, persons pointing to the right]
  pose_persons: [sitting persons, standing persons, lying persons]
  described_person: [$gesture_person, $pose_person]
  described_persons: [$gesture_persons, $pose_persons]
  person_info: [name, pose, gesture]
  colour: [blue, yellow, black, white, red, orange, gray]
  colour_clothe: [$colour (t shirt|shirt|blouse|sweater|coat|jacket)]
  colour_clothes: [$colour (t shirts|shirts|blouses|sweaters|coats|jackets)]
  # ---- objects and talk --------------------------------------------------------------
  comparison: [biggest, largest, smallest, heaviest, lightest, thinnest]
  talk: [something about yourself, the time, what day is today, what day is tomorrow,
         your teams name, your teams country, your teams affiliation, the day of the week,
         the day of the month]
  question: [question, quiz]
  art: [a, an]
  obj_or_category: [$object, $category_singular]
  location_or_room: [$location, $room]
  in_room_or_at_location: ["in the {destination $room}", "at the {destination $location}"]
  in_room_or_at_location_source: ["in the {source $room}", "at the {source $location}"]

# The generator's two command lists and their weights (2025); a command type is drawn from one
# of them, chosen evenly, and a follow-up evenly from its whole group. answerToGestPrsInRoom and
# answerQuestion are the 2023 generator's, which drew without weights: here they get weight 1
# and one share of the foundPers group.
categories:
  people: {goToLoc: 8, findPrsInRoom: 4, meetPrsAtBeac: 4, countPrsInRoom: 1, tellPrsInfoInLoc: 1,
           talkInfoToGestPrsInRoom: 6, answerToGestPrsInRoom: 1, followNameFromBeacToRoom: 1,
           guideNameFromBeacToBeac: 1, guidePrsFromBeacToBeac: 1, guideClothPrsFromBeacToBeac: 1,
           greetClothDscInRm: 1, greetNameInRm: 4, meetNameAtLocThenFindInRm: 1,
           countClothPrsInRoom: 1, tellPrsInfoAtLocToPrsAtLoc: 1, followPrsAtLoc: 1}
  objects: {goToLoc: 4, takeObjFromPlcmt: 2, findObjInRoom: 2, countObjOnPlcmt: 1,
            tellObjPropOnPlcmt: 1, bringMeObjFromPlcmt: 1, tellCatPropOnPlcmt: 1}

commands:
  goToLoc:
    - motion: $go_verb to the {destination $location_or_room}
    - then
    - follow_up: atLoc
  takeObjFromPlcmt:
    - grasp: $take_verb $art {object $obj_or_category} from the {source $placement}
    - and
    - follow_up: hasObj
  findPrsInRoom:
    - find: $find_verb a {person $described_person} in the {destination $room}
    - and
    - follow_up: foundPers
  findObjInRoom:
    - find: $find_verb $art {object $obj_or_category} in the {destination $room}
    - then
    - follow_up: foundObj
  meetPrsAtBeac:
    - meet: $meet_verb {person $name} in the {destination $room}
    - and
    - follow_up: foundPers
  countObjOnPlcmt:
    - tell: tell {person me} {what_to_tell how many} {object $category} there are on the {destination $placement}
  countPrsInRoom:
    - tell: tell {person me} {what_to_tell how many} {object $described_persons} are in the {destination $room}
  tellPrsInfoInLoc:
    - tell: $tell_verb {person me} the {what_to_tell $person_info of the person} $in_room_or_at_location
  tellObjPropOnPlcmt:
    - tell: $tell_verb {person me} what is the {what_to_tell $comparison} {object object} on the {destination $placement}
  talkInfoToGestPrsInRoom:
    - tell: $talk_verb {what_to_tell $talk} to the {person $gesture_person} in the {destination $room}
  answerToGestPrsInRoom:
    - answer: $answer_verb the $question of the {person $gesture_person} in the {destination $room}
  followNameFromBeacToRoom:
    - follow: $follow_verb {person $name} from the {source $location} to the {destination $room}
  guideNameFromBeacToBeac:
    - guide: $guide_verb {person $name} from the {source $location} to the {destination $location_or_room}
  guidePrsFromBeacToBeac:
    - guide: $guide_verb the {person $described_person} from the {source $location} to the {destination $location_or_room}
  guideClothPrsFromBeacToBeac:
    - guide: $guide_verb the {person person wearing $art $colour_clothe} from the {source $location} to the {destination $location_or_room}
  bringMeObjFromPlcmt:
    - take: $bring_verb {person me} $art {object $object} from the {source $placement}
  tellCatPropOnPlcmt:
    - tell: $tell_verb {person me} what is the {what_to_tell $comparison} {object $category_singular} on the {destination $placement}
  greetClothDscInRm:
    - meet: $greet_verb the {person person wearing $art $colour_clothe} in the {destination $room}
    - and
    - follow_up: foundPers
  greetNameInRm:
    - meet: $greet_verb {person $name} in the {destination $room}
    - and
    - follow_up: foundPers
  meetNameAtLocThenFindInRm:
    - meet: $meet_verb {person $name} at the {destination $location}
    - then
    - find: $find_verb {person @person=them} in the {destination $room}
  countClothPrsInRoom:
    - tell: tell {person me} {what_to_tell how many people} in the {destination $room} are wearing {object $colour_clothes}
  tellPrsInfoAtLocToPrsAtLoc:
    - tell: $tell_verb the {what_to_tell $person_info of the person at the $location} to the {person person} at the {destination $location}
  followPrsAtLoc:
    - follow: $follow_verb the {person $described_person} $in_room_or_at_location_source

follow_ups:
  findObj:
    - find: $find_verb $art {object $obj_or_category}
    - and
    - follow_up: foundObj
  findPrs:
    - find: $find_verb the {person $described_person}
    - and
    - follow_up: foundPers
  meetName:
    - meet: $meet_verb {person $name}
    - and
    - follow_up: foundPers
  placeObjOnPlcmt:
    - place: $place_verb {object @object=it} on the {destination $placement}
  putObjInTrash:
    - place: throw {object @object=it} in the {destination trash}
  deliverObjToMe:
    - take: $deliver_verb {object @object=it} to {person me}
  deliverObjToPrsInRoom:
    - take: $deliver_verb {object @object=it} to the {person $described_person} in the {destination $room}
  deliverObjToNameAtBeac:
    - take: $deliver_verb {object @object=it} to {person $name} in the {destination $room}
  talkInfo:
    - tell: $talk_verb {what_to_tell $talk}
  answerQuestion:
    - answer: $answer_verb a $question
  followPrs:
    - follow: $follow_verb {person @person=them}
  followPrsToRoom:
    - follow: $follow_verb {person @person=them} to the {destination $location_or_room}
  guidePrsToBeacon:
    - guide: $guide_verb {person @person=them} to the {destination $location_or_room}
  takeObj:
    - grasp: $take_verb {object @object=it}
    - and
    - follow_up: hasObj

follow_up_groups:
  atLoc: [findPrs, meetName, findObj]
  foundPers: [talkInfo, answerQuestion, followPrs, followPrsToRoom, guidePrsToBeacon]
  foundObj: [takeObj]
  hasObj: [putObjInTrash, placeObjOnPlcmt, deliverObjToMe, deliverObjToPrsInRoom, deliverObjToNameAtBeac]
