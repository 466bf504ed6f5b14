def v_beep_for_each_day_of_week():
    """Beeps only for the five working days (wrong count)."""
    for i in range(5):
        play_sound(sound="beep")
        wait(seconds=0.5)
