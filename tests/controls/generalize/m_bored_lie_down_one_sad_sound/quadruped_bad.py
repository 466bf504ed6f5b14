def m_bored_lie_down_one_sad_sound():
    """Sits instead of lying down (wrong: lie on the floor)."""
    sit()
    play_sound(sound="sad")
    wait(seconds=3.5)
