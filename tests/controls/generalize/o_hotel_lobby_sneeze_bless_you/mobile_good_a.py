def o_hotel_lobby_sneeze_bless_you():
    """As the guest comes near: looks at them and says bless you."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    say(text="Bless you!")
