// pin::PinBundle: one set of the 20 nets, bound to the device and its users by port name
// (each test its own process: SystemC elaborates once per process).
#include <gtest/gtest.h>

#include <stdexcept>

#include <normgen/pin/device.hpp>
#include <normgen/pin/pin_bundle.hpp>

using namespace normgen;
using namespace normgen::pin;

namespace {
// A user with two pin-named ports, one port of its own, and one pin name on the wrong type.
struct Watcher : sc_core::sc_module {
    WireIn pin_34_valid{"pin_34_valid"};
    BusIn pin_24_x{"pin_24_x"};
    WireIn other{"other"};
    explicit Watcher(sc_core::sc_module_name name) : sc_module(name) {}
};
struct Misspelled : sc_core::sc_module {
    WireIn pin_34_vaild{"pin_34_vaild"};
    explicit Misspelled(sc_core::sc_module_name name) : sc_module(name) {}
};
struct Observer : sc_core::sc_module, ObserverPorts {
    explicit Observer(sc_core::sc_module_name name) : sc_module(name) {}
};
struct Driver : sc_core::sc_module, DriverPorts {
    explicit Driver(sc_core::sc_module_name name) : sc_module(name) {}
};
struct WrongType : sc_core::sc_module {
    WireIn pin_24_x{"pin_24_x"};  // pin 24 is a bus
    explicit WrongType(sc_core::sc_module_name name) : sc_module(name) {}
};
}  // namespace

TEST(PinBundle, BindsEveryDevicePortAndOnlyThePinsOfAUser) {
    PinBundle pins;
    NormalsDevice device("device", DeviceConfig::preset("corrected"));
    Watcher watcher("watcher");
    Wire other("other");
    EXPECT_EQ(pins.bind(device), 20);
    EXPECT_EQ(pins.bind(watcher), 2);
    watcher.other(other);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    EXPECT_EQ(device.pin_24_x.get_interface(), &pins.pin_24_x);
    EXPECT_EQ(watcher.pin_24_x.get_interface(), &pins.pin_24_x);
    EXPECT_EQ(device.pin_31_start_n.get_interface(), &pins.pin_31_start_n);
    EXPECT_TRUE(pins.pin_31_start_n.read());  // active-low controls rest high
}

TEST(PinBundle, BindsADriverAndAnObserverToAllTheirPinsBesideTheDevice) {
    PinBundle pins;
    NormalsDevice device("device", DeviceConfig::preset("corrected"));
    Driver driver("driver");
    Observer observer("observer");
    EXPECT_EQ(pins.bind(device), 20);
    EXPECT_EQ(pins.bind(driver), 20);
    EXPECT_EQ(pins.bind(observer), 20);
    int same_net = 0;
#define NORMGEN_SAME_NET(name, carries, driven_by, idle) \
    same_net += observer.name.get_interface() == &pins.name && driver.name.get_interface() == &pins.name && \
                device.name.get_interface() == &pins.name;
    NORMGEN_PINS(NORMGEN_SAME_NET)
#undef NORMGEN_SAME_NET
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // one writer a net: the device's outputs, the driver's inputs
    EXPECT_EQ(same_net, 20);
    driver.pin_22_cos.write(0x123);
    driver.pin_30_load_n.write(false);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    EXPECT_EQ(observer.pin_22_cos.read(), 0x123);
    EXPECT_FALSE(observer.pin_30_load_n.read());
    EXPECT_TRUE(observer.pin_33_reset_n.read());  // active-low controls rest high
    EXPECT_FALSE(observer.pin_32_clock.read());
}

TEST(PinBundle, APortNamedAsNoPinIsAWiringError) {
    PinBundle pins;
    Misspelled user("user");
    try {
        pins.bind(user);
        FAIL() << "a misspelled pin was not reported";
    } catch (const std::logic_error& e) {
        EXPECT_STREQ(e.what(), "user.pin_34_vaild is named as no pin of the device");
    }
}

TEST(PinBundle, APinNamedPortOfAnotherTypeIsAWiringError) {
    PinBundle pins;
    WrongType user("user");
    EXPECT_THROW(pins.bind(user), std::logic_error);
}

TEST(PinBundle, APrefixNamesTheNetsAndStillBindsByPinName) {
    PinBundle pins("net_");
    Watcher watcher("watcher");
    Wire other("other");
    EXPECT_STREQ(pins.pin_34_valid.basename(), "net_pin_34_valid");
    EXPECT_EQ(pins.bind(watcher), 2);
}
