def v_say_ding_twice_no_sound_effects():
    """Plays the chime twice (a sound, not the word)."""
    play_sound(sound="chime")
    wait(seconds=1.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
