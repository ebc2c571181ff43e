# Which SLURP intents (data/slurp/devel.jsonl) a service robot can carry out, and as which
# GPSR action / FBM3 frame; the decision and its reasons are docs/annotation.md, "Requests to a
# home assistant (SLURP)". SLURP's intents say what was asked of a voice assistant, not whether a
# robot can do it.
#
# How it is used: the gold commands of a SLURP line, for a domain (gpsr or fbm3), are
#   1. lines[slurp_id][domain] where the line is listed under `lines:` (gold JSON form of
#      docs/annotation.md: action, slots, referents);
#   2. otherwise one command of the intent's action for that domain, with no slots.
# Every intent's own action here is `other` / `OTHER`: no intent is doable on every line. An intent
# with `mixed:` has some lines that are robot commands; `mixed` names what they are (most of
# them), and every one of them is listed under `lines:` with its gold commands, in both domains.
# So a line not listed under `lines:` is out of domain for the robot, a listed line is a robot
# command (in FBM3 only the drink wishes are; tell and answer have no FBM3 frame).
# Covers every intent that occurs in devel.jsonl (71) and every robot line of them (46).
intents:
  alarm_query: {gpsr: other, fbm3: OTHER}  # 19 lines
  alarm_remove: {gpsr: other, fbm3: OTHER}  # 14 lines
  alarm_set: {gpsr: other, fbm3: OTHER}  # 30 lines
  audio_volume_down: {gpsr: other, fbm3: OTHER}  # 8 lines
  audio_volume_mute: {gpsr: other, fbm3: OTHER}  # 15 lines
  audio_volume_up: {gpsr: other, fbm3: OTHER}  # 12 lines
  calendar_query: {gpsr: other, fbm3: OTHER}  # 99 lines
  calendar_remove: {gpsr: other, fbm3: OTHER}  # 47 lines
  calendar_set: {gpsr: other, fbm3: OTHER}  # 130 lines
  cleaning: {gpsr: other, fbm3: OTHER}  # 1 line: cleaning: an action the robot does not have
  cooking_query: {gpsr: other, fbm3: OTHER}  # 2 lines
  cooking_recipe: {gpsr: other, fbm3: OTHER}  # 41 lines
  datetime_convert: {gpsr: other, fbm3: OTHER}  # 9 lines: time zones and conversions: a world clock the robot has not got
  datetime_query: {gpsr: other, fbm3: OTHER, mixed: {gpsr: tell, fbm3: OTHER}}  # 63 lines, 17 robot lines: the time, date or day here and now is tell; other places, time zones, other dates, holidays, yes/no: other
  email_addcontact: {gpsr: other, fbm3: OTHER}  # 5 lines
  email_query: {gpsr: other, fbm3: OTHER}  # 72 lines
  email_querycontact: {gpsr: other, fbm3: OTHER}  # 16 lines
  email_sendemail: {gpsr: other, fbm3: OTHER}  # 63 lines
  factoid: {gpsr: other, fbm3: OTHER}  # 1 line: general knowledge: other
  general_greet: {gpsr: other, fbm3: OTHER}  # 1 line: a greeting to the robot, no command
  general_joke: {gpsr: other, fbm3: OTHER, mixed: {gpsr: tell, fbm3: OTHER}}  # 15 lines, 11 robot lines: asking for a joke is tell; searching the internet for jokes, opening a jokes app: other
  general_quirky: {gpsr: other, fbm3: OTHER, mixed: {gpsr: answer, fbm3: OTHER}}  # 103 lines, 1 robot line: chit-chat, opinions, knowledge; one "answer this question ..." is answer
  greet: {gpsr: other, fbm3: OTHER}  # 1 line: a greeting to the robot, no command
  hue_lightoff: {gpsr: other, fbm3: OTHER}  # 1 line
  hue_lightup: {gpsr: other, fbm3: OTHER}  # 1 line
  iot_cleaning: {gpsr: other, fbm3: OTHER}  # 18 lines: cleaning, robot vacuums: an action the robot does not have
  iot_coffee: {gpsr: other, fbm3: OTHER, mixed: {gpsr: take, fbm3: BRINGING}}  # 14 lines, 3 robot lines: a wish for a coffee is a request (take / BRINGING); making, brewing, starting the machine: other
  iot_hue_lightchange: {gpsr: other, fbm3: OTHER}  # 22 lines
  iot_hue_lightdim: {gpsr: other, fbm3: OTHER}  # 17 lines
  iot_hue_lightoff: {gpsr: other, fbm3: OTHER}  # 16 lines
  iot_hue_lighton: {gpsr: other, fbm3: OTHER}  # 5 lines
  iot_hue_lightup: {gpsr: other, fbm3: OTHER}  # 11 lines
  iot_wemo_off: {gpsr: other, fbm3: OTHER}  # 5 lines
  iot_wemo_on: {gpsr: other, fbm3: OTHER}  # 7 lines
  likeness: {gpsr: other, fbm3: OTHER}  # 1 line
  lists_createoradd: {gpsr: other, fbm3: OTHER}  # 25 lines
  lists_query: {gpsr: other, fbm3: OTHER}  # 48 lines
  lists_remove: {gpsr: other, fbm3: OTHER}  # 37 lines
  music: {gpsr: other, fbm3: OTHER}  # 7 lines
  music_dislikeness: {gpsr: other, fbm3: OTHER}  # 2 lines
  music_likeness: {gpsr: other, fbm3: OTHER}  # 15 lines
  music_query: {gpsr: other, fbm3: OTHER}  # 30 lines
  music_settings: {gpsr: other, fbm3: OTHER}  # 8 lines
  news_query: {gpsr: other, fbm3: OTHER}  # 82 lines
  play_audiobook: {gpsr: other, fbm3: OTHER}  # 35 lines
  play_game: {gpsr: other, fbm3: OTHER}  # 22 lines
  play_music: {gpsr: other, fbm3: OTHER}  # 116 lines
  play_podcasts: {gpsr: other, fbm3: OTHER}  # 32 lines
  play_radio: {gpsr: other, fbm3: OTHER}  # 46 lines
  podcasts: {gpsr: other, fbm3: OTHER}  # 2 lines
  post: {gpsr: other, fbm3: OTHER}  # 1 line
  qa_currency: {gpsr: other, fbm3: OTHER}  # 32 lines: general knowledge: other
  qa_definition: {gpsr: other, fbm3: OTHER}  # 55 lines: general knowledge: other
  qa_factoid: {gpsr: other, fbm3: OTHER}  # 89 lines: general knowledge: other, as gpsr_dev/034
  qa_maths: {gpsr: other, fbm3: OTHER}  # 13 lines: general knowledge: other
  qa_stock: {gpsr: other, fbm3: OTHER}  # 24 lines: general knowledge: other
  query: {gpsr: other, fbm3: OTHER, mixed: {gpsr: tell, fbm3: OTHER}}  # 10 lines, 1 robot line: one line asks for the time (tell); the rest are weather forecasts, lists, email, calendar
  quirky: {gpsr: other, fbm3: OTHER}  # 2 lines
  recommendation_events: {gpsr: other, fbm3: OTHER}  # 26 lines
  recommendation_locations: {gpsr: other, fbm3: OTHER}  # 31 lines
  recommendation_movies: {gpsr: other, fbm3: OTHER}  # 12 lines
  set: {gpsr: other, fbm3: OTHER}  # 2 lines
  social_post: {gpsr: other, fbm3: OTHER}  # 49 lines
  social_query: {gpsr: other, fbm3: OTHER}  # 18 lines
  takeaway_order: {gpsr: other, fbm3: OTHER}  # 20 lines
  takeaway_query: {gpsr: other, fbm3: OTHER}  # 24 lines
  transport_query: {gpsr: other, fbm3: OTHER}  # 36 lines
  transport_taxi: {gpsr: other, fbm3: OTHER}  # 27 lines
  transport_ticket: {gpsr: other, fbm3: OTHER}  # 25 lines
  transport_traffic: {gpsr: other, fbm3: OTHER}  # 22 lines
  weather_query: {gpsr: other, fbm3: OTHER, mixed: {gpsr: tell, fbm3: OTHER}}  # 123 lines, 13 robot lines: the weather or temperature here and now is tell; forecasts, other days and places, advice, yes/no: other
lines:
  127:
    intent: datetime_query
    text: "whats the day today"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "day"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  434:
    intent: datetime_query
    text: "what day is it today"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "day"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  465:
    intent: datetime_query
    text: "what's the date"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "date"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  480:
    intent: datetime_query
    text: "tell me the hour"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "hour", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1027:
    intent: datetime_query
    text: "can i have today's date"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "today's date"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1125:
    intent: datetime_query
    text: "today date"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "today date"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1241:
    intent: datetime_query
    text: "tell me what time it is"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "what time it is", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1818:
    intent: datetime_query
    text: "tell me current time"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "current time", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1934:
    intent: datetime_query
    text: "what is the current date time group"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "current date time group"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2154:
    intent: datetime_query
    text: "could you tell me what time it is"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "what time it is", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2425:
    intent: datetime_query
    text: "tell me what time is it"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "what time is it", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2835:
    intent: datetime_query
    text: "tell me the date today"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "date", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2943:
    intent: datetime_query
    text: "what's today's date"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "today's date"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  3705:
    intent: datetime_query
    text: "what is the date and time for today"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "date and time"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  3744:
    intent: datetime_query
    text: "let me know the time"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "time", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  5655:
    intent: datetime_query
    text: "just let me know the current date today"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "current date", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  13624:
    intent: datetime_query
    text: "tell me time it is"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "time it is", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2763:
    intent: query
    text: "show me the time"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "time", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  638:
    intent: general_joke
    text: "can you find an animal joke for me"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "animal joke", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1948:
    intent: general_joke
    text: "funny joke"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "funny joke"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2196:
    intent: general_joke
    text: "hey share me some joke to make me happy"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "joke", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  4156:
    intent: general_joke
    text: "hey olly tell me a joke"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "joke", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  4745:
    intent: general_joke
    text: "i want a nerd joke"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "nerd joke"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  4775:
    intent: general_joke
    text: "can you tell me a nice joke"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "nice joke", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  4911:
    intent: general_joke
    text: "tell me joke"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "joke", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  5183:
    intent: general_joke
    text: "tell a joke"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "joke"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  6490:
    intent: general_joke
    text: "sarcastic jokes"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "sarcastic jokes"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  6607:
    intent: general_joke
    text: "jokes"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "jokes"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  6648:
    intent: general_joke
    text: "joke of the day"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "joke of the day"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  657:
    intent: weather_query
    text: "what is status of current weather"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "status of current weather"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1196:
    intent: weather_query
    text: "what is the weather condition today"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "weather condition"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1327:
    intent: weather_query
    text: "what is weather today"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "weather"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2140:
    intent: weather_query
    text: "siri how is the weather outside"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "weather"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2179:
    intent: weather_query
    text: "can you please tell me the current weather condition"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "current weather condition", "person": "me"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  2889:
    intent: weather_query
    text: "what is the weather here"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "weather"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  3121:
    intent: weather_query
    text: "is it sunny what s the temperature"
    gpsr: [{"action": "other", "slots": {}, "referents": {}}, {"action": "tell", "slots": {"what_to_tell": "temperature"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}, {"action": "OTHER", "slots": {}, "referents": {}}]
  3340:
    intent: weather_query
    text: "ok google what's the weather like"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "weather"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  3880:
    intent: weather_query
    text: "what is the weather like now"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "weather"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  3970:
    intent: weather_query
    text: "what's the weather right now"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "weather"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  4538:
    intent: weather_query
    text: "the weather predictions you gave me are for the wrong city i want to know the temperature where i am at"
    gpsr: [{"action": "other", "slots": {}, "referents": {}}, {"action": "tell", "slots": {"what_to_tell": "temperature"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}, {"action": "OTHER", "slots": {}, "referents": {}}]
  4872:
    intent: weather_query
    text: "what is the current temperature"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "current temperature"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  5621:
    intent: weather_query
    text: "temperature now"
    gpsr: [{"action": "tell", "slots": {"what_to_tell": "temperature"}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  13349:
    intent: general_quirky
    text: "answer this question what's the first boss in super mario bros"
    gpsr: [{"action": "answer", "slots": {}, "referents": {}}]
    fbm3: [{"action": "OTHER", "slots": {}, "referents": {}}]
  1569:
    intent: iot_coffee
    text: "can i have an espresso please"
    gpsr: [{"action": "take", "slots": {"object": "espresso"}, "referents": {}}]
    fbm3: [{"action": "BRINGING", "slots": {"theme": "an espresso"}, "referents": {}}]
  2599:
    intent: iot_coffee
    text: "i would like coffee now"
    gpsr: [{"action": "take", "slots": {"object": "coffee"}, "referents": {}}]
    fbm3: [{"action": "BRINGING", "slots": {"theme": "coffee"}, "referents": {}}]
  5989:
    intent: iot_coffee
    text: "i would like some coffee now"
    gpsr: [{"action": "take", "slots": {"object": "coffee"}, "referents": {}}]
    fbm3: [{"action": "BRINGING", "slots": {"theme": "some coffee"}, "referents": {}}]
