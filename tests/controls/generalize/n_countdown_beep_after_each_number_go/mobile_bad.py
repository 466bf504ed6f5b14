def n_countdown_beep_after_each_number_go():
    """Says the whole countdown in one breath and beeps three times after it (wrong: a beep after each number)."""
    say(text="Three, two, one")
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
    say(text="Go!")
