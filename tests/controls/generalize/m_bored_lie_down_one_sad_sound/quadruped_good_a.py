def m_bored_lie_down_one_sad_sound():
    """Lies down, one sad sound, and stays down."""
    lie_down()
    play_sound(sound="sad")
    wait(seconds=3.5)
