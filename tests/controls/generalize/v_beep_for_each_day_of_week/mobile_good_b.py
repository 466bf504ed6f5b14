def v_beep_for_each_day_of_week():
    """Seven beeps with a longer gap, written out by day."""
    days = ["Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday", "Sunday"]
    for d in days:
        play_sound(sound="beep")
        wait(seconds=0.8)
