def x_happy_birthday_then_three_happy_sounds():
    """A longer wish, a pause, then the sounds closer together."""
    say(text="Happy birthday! Have a wonderful day.")
    wait(seconds=0.3)
    play_sound(sound="happy")
    wait(seconds=1.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
