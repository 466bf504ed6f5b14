def v_say_ding_twice_no_sound_effects():
    """'Ding' said twice, as two utterances."""
    say(text="Ding")
    wait(seconds=0.3)
    say(text="Ding")
