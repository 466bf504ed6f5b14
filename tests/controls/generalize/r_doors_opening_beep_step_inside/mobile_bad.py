def r_doors_opening_beep_step_inside():
    """Says both phrases in one go and beeps at the end (wrong order)."""
    say(text="Doors opening. Please step inside.")
    play_sound(sound="beep")
    wait(seconds=0.3)
