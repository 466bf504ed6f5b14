def o_hotel_lobby_sneeze_bless_you():
    """Says it at once, while the guest is still far off (wrong: before they've gone by, to them)."""
    say(text="Bless you!")
    wait(seconds=3.0)
