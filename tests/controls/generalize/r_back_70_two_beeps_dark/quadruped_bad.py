def r_back_70_two_beeps_dark():
    """Beeps twice while backing up instead of after (wrong: the beeps come before the reversing is over)."""
    play_sound(sound="beep")
    walk(distance=-0.35)
    play_sound(sound="beep")
    walk(distance=-0.35)
