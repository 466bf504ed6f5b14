def x_happy_birthday_then_three_happy_sounds():
    """The words, then three happy sounds."""
    say(text="Happy birthday!")
    for i in range(3):
        play_sound(sound="happy")
        wait(seconds=1.1)
