from robot_nlu.data.text import normalize, tokenize


def test_spoken_style_lowercase_no_punctuation_numbers_in_words():
    assert normalize("Go to the Kitchen, then bring me 3 Cokes!") == \
        "go to the kitchen then bring me three cokes"
    assert tokenize("Robot: tell me the time.") == ["robot", "tell", "me", "the", "time"]


def test_apostrophes_inside_words_stay_and_odd_characters_go():
    assert normalize("the person's cup \u2019n\u2019 'quoted'") == "the person's cup n quoted"
    assert normalize("\x00\x07 go\tto   the hall \U0001F600") == "go to the hall"
    assert normalize("") == ""


def test_large_and_decimal_numbers():
    assert normalize("21") == "twenty one"
    assert normalize("2.5 m") == "two point five m"
