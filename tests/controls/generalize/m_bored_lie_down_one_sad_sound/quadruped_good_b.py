def m_bored_lie_down_one_sad_sound():
    """The sad sound first, a slow flop to the floor, four seconds there, then up again."""
    play_sound(sound="sad")
    lie_down(speed_scale=0.3)
    wait(seconds=4.0)
    stand()
