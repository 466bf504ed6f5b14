def v_say_ding_twice_no_sound_effects():
    """Both dings in one utterance."""
    say(text="Ding! Ding!")
