def q_seem_tired_sad_sound_exactly_twice():
    """Lies down wearily and sighs twice."""
    lie_down(speed_scale=0.4)
    play_sound(sound="sad")
    wait(seconds=2.0)
    play_sound(sound="sad")
    wait(seconds=1.0)
