def v_sit_sad_then_stand_happy():
    """Plays the sad sound before sitting down (not while sitting)."""
    play_sound(sound="sad")
    wait(seconds=1.3)
    sit()
    stand()
    play_sound(sound="happy")
    wait(seconds=1.1)
